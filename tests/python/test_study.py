"""The 64-run study: the same rows serially, on a local pool and on a Dask cluster of a scheduler
and two worker processes started here on 127.0.0.1; a worker killed mid-study loses no row;
SIGINT then --resume completes it with the same rows."""

import contextlib
import csv
import os
import signal
import socket
import subprocess
import sys
import time

import pytest

import omnicaster.study as study
from conftest import DATA, python_env

PLAN = os.path.join(DATA, "study.toml")
RUNS = 64


def rows_of(folder):
    path = os.path.join(folder, "results.csv")
    if not os.path.exists(path):
        return []
    with open(path, newline="") as f:
        return [r for r in csv.reader(f)][1:]


def wait_for_rows(folder, count, process, limit=120.0):
    """Until results.csv has `count` rows (or the process ends, or the time runs out)."""
    end = time.monotonic() + limit
    while time.monotonic() < end and process.poll() is None:
        if len(rows_of(folder)) >= count:
            return
        time.sleep(0.02)
    raise AssertionError(f"{count} rows not reached (have {len(rows_of(folder))})")


def free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


@contextlib.contextmanager
def processes():
    """Started processes, each stopped by its own id at the end (whatever the test did)."""
    started = []
    try:
        yield started
    finally:
        for p in started:
            if p.poll() is None:
                p.kill()
        for p in started:
            with contextlib.suppress(subprocess.TimeoutExpired):
                p.wait(timeout=10)


def start_cluster(started, tmp_path):
    """dask-scheduler and two single-threaded dask-worker processes (no nanny: a killed worker
    stays dead) on 127.0.0.1; returns (address, workers)."""
    port = free_port()
    address = f"tcp://127.0.0.1:{port}"
    env = python_env()
    log = open(tmp_path / "cluster.log", "w")
    started.append(subprocess.Popen(
        [sys.executable, "-m", "distributed.cli.dask_scheduler", "--host", "127.0.0.1", "--port",
         str(port), "--dashboard-address", ":0", "--idle-timeout", "300"],
        env=env, stdout=log, stderr=subprocess.STDOUT))
    workers = []
    for k in range(2):
        w = subprocess.Popen(
            [sys.executable, "-m", "distributed.cli.dask_worker", address, "--nthreads", "1",
             "--no-nanny", "--host", "127.0.0.1", "--dashboard-address", ":0", "--name", f"w{k}",
             "--death-timeout", "60"],
            env=env, stdout=log, stderr=subprocess.STDOUT)
        started.append(w)
        workers.append(w)
    from distributed import Client

    with Client(address, timeout="30s") as client:
        client.wait_for_workers(2, timeout=60)
    return address, workers


def study_process(args, tmp_path):
    return subprocess.Popen([sys.executable, "-m", "omnicaster.study", PLAN, *args],
                            env=python_env(), stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                            text=True, start_new_session=True)


@pytest.fixture(scope="module")
def serial(tmp_path_factory):
    out = tmp_path_factory.mktemp("serial")
    rows = study.run(PLAN, str(out), workers=1, progress=False)
    assert len(rows) == RUNS
    assert not any(r["error"] for r in rows), [r["error"] for r in rows if r["error"]]
    # every combination once, each with its own figures
    assert len({(r["geometry.caster_offset"], r["geometry.wheel_radius"], r["world"])
                for r in rows}) == RUNS
    assert len({r["state_hash"] for r in rows}) == RUNS
    assert os.path.getsize(out / "plot.png") > 10_000
    return rows_of(out)


def test_a_local_pool_gives_the_serial_rows(serial, tmp_path):
    study.run(PLAN, str(tmp_path), workers=2, progress=False)
    assert rows_of(tmp_path) == serial


def test_a_dask_cluster_gives_the_serial_rows_and_loses_none_to_a_killed_worker(serial, tmp_path):
    with processes() as started:
        address, workers = start_cluster(started, tmp_path)
        from distributed import Client

        with Client(address, timeout="30s") as client:
            study.run(PLAN, str(tmp_path / "cluster"), client=client, progress=False)
        assert rows_of(tmp_path / "cluster") == serial

        p = study_process(["--out", str(tmp_path / "killed"), "--scheduler", address], tmp_path)
        started.append(p)
        wait_for_rows(tmp_path / "killed", 6, p)
        assert len(rows_of(tmp_path / "killed")) < RUNS
        workers[0].kill()  # SIGKILL: its running run and queued ones go to the other worker
        _, err = p.communicate(timeout=300)
        assert p.returncode == 0, err
        assert workers[0].wait(timeout=10) == -signal.SIGKILL
        assert rows_of(tmp_path / "killed") == serial


def test_sigint_then_resume_gives_the_serial_rows(serial, tmp_path):
    with processes() as started:
        p = study_process(["--out", str(tmp_path), "--workers", "2"], tmp_path)
        started.append(p)
        wait_for_rows(tmp_path, 6, p)
        os.kill(p.pid, signal.SIGINT)
        _, err = p.communicate(timeout=120)
        assert p.returncode == 130, err
        assert "--resume" in err
        kept = rows_of(tmp_path)
        assert 6 <= len(kept) < RUNS
        assert all(row in serial for row in kept)  # complete rows, each as it is serially

        p = study_process(["--out", str(tmp_path), "--workers", "2", "--resume"], tmp_path)
        started.append(p)
        out, err = p.communicate(timeout=300)
        assert p.returncode == 0, err
        assert rows_of(tmp_path) == serial


def test_a_failing_run_is_recorded_and_the_study_goes_on(tmp_path):
    plan = {"robot": "paper-4", "scripts": [os.path.join(DATA, "short.toml")],
            "grid": {"geometry.caster_offset": [0.02, -0.01]}}
    rows = study.run(plan, str(tmp_path), workers=1, progress=False)
    assert rows[0]["error"] == "" and rows[0]["state_hash"]
    assert "caster_offset" in rows[1]["error"] and rows[1]["state_hash"] == ""


def test_random_plans_are_deterministic(tmp_path):
    plan = {"robot": "paper-4", "scripts": [os.path.join(DATA, "short.toml")],
            "random": {"samples": 3, "seed": 5, "geometry.caster_offset": [0.01, 0.04]}}
    a = study.run(plan, str(tmp_path / "a"), workers=1, progress=False)
    b = study.run(plan, str(tmp_path / "b"), workers=1, progress=False)
    assert a == b and len({r["geometry.caster_offset"] for r in a}) == 3
