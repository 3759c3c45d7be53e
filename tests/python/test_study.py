"""The 64-run study: the same rows serially, on a local pool and on a Dask cluster of a scheduler
and two worker processes started here on 127.0.0.1; a worker killed mid-study loses no row;
SIGINT then --resume completes it with the same rows, and so after a pool's process is killed
(exit 1, one line). A study that stops before its first row (an unreachable scheduler, SIGINT)
leaves an existing results.csv byte for byte."""

import contextlib
import csv
import glob
import os
import re
import signal
import socket
import subprocess
import sys
import time
from pathlib import Path

import pytest

import omnicaster.study as study
from conftest import DATA, python_env

PLAN = os.path.join(DATA, "study.toml")
RUNS = 64
OLD = b"run_id,from an earlier study\nabc,1\n"  # a results.csv that must survive as it is


def rows_of(folder):
    path = os.path.join(folder, "results.csv")
    if not os.path.exists(path):
        return []
    with open(path, newline="") as f:
        return [r for r in csv.reader(f)][1:]


def wait_until(condition, process, limit=120.0, interval=0.02):
    """Until condition() (or the process ends, or the time runs out: an AssertionError)."""
    end = time.monotonic() + limit
    while time.monotonic() < end and process.poll() is None:
        if condition():
            return
        time.sleep(interval)
    raise AssertionError("not reached")


def wait_for_rows(folder, count, process, limit=120.0):
    """Until results.csv has `count` rows (or the process ends, or the time runs out)."""
    try:
        wait_until(lambda: len(rows_of(folder)) >= count, process, limit)
    except AssertionError:
        raise AssertionError(f"{count} rows not reached (have {len(rows_of(folder))})") from None


def messages(err):
    """stderr's lines but the progress bar's ("study: 40%|…")."""
    return [line for line in re.split(r"[\r\n]", err) if line and not line.startswith("study:")]


def pool_processes(pid):
    """The process ids of the local pool's workers under the study process `pid`."""
    out = []
    for children in glob.glob(f"/proc/{pid}/task/*/children"):
        with open(children) as f:
            for child in f.read().split():
                with contextlib.suppress(OSError), open(f"/proc/{child}/cmdline", "rb") as c:
                    if b"--multiprocessing-fork" in c.read():
                        out.append(int(child))
    return out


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
    # each value loads on its own (plan.check), but this offset with this radius overlaps
    plan = {"robot": "paper-4", "scripts": [os.path.join(DATA, "short.toml")],
            "grid": {"geometry.caster_offset": [0.02, 0.2], "geometry.wheel_radius": [0.02, 0.04]}}
    rows = study.run(plan, str(tmp_path), workers=1, progress=False)
    assert rows[0]["error"] == "" and rows[0]["state_hash"]
    assert "overlap" in rows[3]["error"] and rows[3]["state_hash"] == ""


def test_random_plans_are_deterministic(tmp_path):
    plan = {"robot": "paper-4", "scripts": [os.path.join(DATA, "short.toml")],
            "random": {"samples": 3, "seed": 5, "geometry.caster_offset": [0.01, 0.04]}}
    a = study.run(plan, str(tmp_path / "a"), workers=1, progress=False)
    b = study.run(plan, str(tmp_path / "b"), workers=1, progress=False)
    assert a == b and len({r["geometry.caster_offset"] for r in a}) == 3


def test_a_random_sample_drawn_twice_is_one_run(tmp_path):
    plan = study.plan_from_dict({"robot": "paper-4", "scripts": ["short.toml"],
                                 "random": {"samples": 40, "geometry.count": [3, 5]}})
    runs = plan.runs(DATA)
    assert sorted(r["columns"]["geometry.count"] for r in runs) == [3, 4, 5]
    assert len({r["run_id"] for r in runs}) == 3


def test_an_unreachable_scheduler_leaves_results_csv_as_it_was(tmp_path):
    """Exit 1 after the connection timeout (SIGINT while connecting: exit 130), one line naming the
    address, nothing written."""
    (tmp_path / "results.csv").write_bytes(OLD)
    address = f"tcp://127.0.0.1:{free_port()}"  # nothing listens there
    with processes() as started:
        waited = study_process(["--out", str(tmp_path), "--scheduler", address], tmp_path)
        stopped = study_process(["--out", str(tmp_path), "--scheduler", address], tmp_path)
        started += [waited, stopped]
        time.sleep(8)  # within the 20 s of the connection's timeout, after the plan's checks
        os.kill(stopped.pid, signal.SIGINT)
        _, err = stopped.communicate(timeout=60)
        assert stopped.returncode == 130 and len(messages(err)) == 1, err
        _, err = waited.communicate(timeout=120)
        assert waited.returncode == 1 and len(messages(err)) == 1, err
        assert messages(err)[0].startswith("omnicaster.study: ") and address in err
    assert (tmp_path / "results.csv").read_bytes() == OLD
    assert os.listdir(tmp_path) == ["results.csv"]


def test_sigint_before_the_first_row_leaves_results_csv_as_it_was(tmp_path):
    (tmp_path / "results.csv").write_bytes(OLD)
    plan = tmp_path / "plan.toml"  # runs of a second or so: SIGINT comes before the first ends
    plan.write_text('robot = "paper-4"\nscripts = ["figure8"]\n[grid]\n'
                    '"geometry.caster_offset" = [0.02, 0.03, 0.04]\n')

    def started_pool():  # both of the pool's processes have loaded omnicaster: their runs began
        pids = pool_processes(p.pid)
        return len(pids) == 2 and all(b"_omnicaster" in Path(f"/proc/{pid}/maps").read_bytes()
                                      for pid in pids)

    with processes() as started:
        p = subprocess.Popen([sys.executable, "-m", "omnicaster.study", str(plan), "--out",
                              str(tmp_path), "--workers", "2"], env=python_env(),
                             stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                             start_new_session=True)
        started.append(p)
        wait_until(started_pool, p, interval=0.005)
        # the new study's file is there, not yet results.csv
        assert (tmp_path / "results.csv").read_bytes() == OLD
        assert glob.glob(str(tmp_path / ".results-*.csv"))
        os.kill(p.pid, signal.SIGINT)
        _, err = p.communicate(timeout=120)
        assert p.returncode == 130 and len(messages(err)) == 1, err
        assert "as it was" in messages(err)[0]
    assert (tmp_path / "results.csv").read_bytes() == OLD
    assert sorted(os.listdir(tmp_path)) == ["plan.toml", "results.csv"]


def test_a_killed_pool_process_stops_the_study_in_one_line_and_resume_finishes_it(serial, tmp_path):
    with processes() as started:
        p = study_process(["--out", str(tmp_path), "--workers", "2"], tmp_path)
        started.append(p)
        wait_for_rows(tmp_path, 4, p)
        os.kill(pool_processes(p.pid)[0], signal.SIGKILL)
        _, err = p.communicate(timeout=120)
        assert p.returncode == 1 and len(messages(err)) == 1, err
        assert "--resume" in messages(err)[0]
        kept = rows_of(tmp_path)
        assert 4 <= len(kept) < RUNS and all(row in serial for row in kept)

        p = study_process(["--out", str(tmp_path), "--workers", "2", "--resume"], tmp_path)
        started.append(p)
        _, err = p.communicate(timeout=300)
        assert p.returncode == 0, err
        assert rows_of(tmp_path) == serial
