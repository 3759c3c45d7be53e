"""Parameter studies (app/python/README.md, Studies): every run of a plan on this process, a local
process pool, or a Dask cluster; one row of results.csv per run, written when it ends.

    python3 -m omnicaster.study PLAN.toml --out DIR [--workers N | --scheduler tcp://HOST:PORT]
    omnicaster.study.run("plan.toml", "out/study", workers=2)
"""

import os
import signal
import sys

from .plan import PlanError, load_plan, plan_from_dict
from .results import Results, plot
from .runner import FIGURES, run_one

__all__ = ["run", "load_plan", "plan_from_dict", "PlanError", "StudyError", "Interrupted",
           "FIGURES", "run_one"]

CONNECT_TIMEOUT = "20s"  # to reach --scheduler, before anything is written


class Interrupted(Exception):
    """SIGINT stopped the study; the rows done are in results.csv (--resume finishes it)."""


class StudyError(RuntimeError):
    """The study could not start (the scheduler unreachable, `out` not writable) or go on (a
    worker lost for good); the rows done are in results.csv."""


def _one_line(e):
    if isinstance(e, OSError) and e.strerror:
        return f"{e.filename}: {e.strerror}" if e.filename else e.strerror
    return " ".join(str(e).split()) or type(e).__name__


def _rows_done(results, total):
    if not results.count:
        return f"no run ended ({results.path} is as it was)"
    return f"{results.count} of {total} runs in {results.path}; --resume runs the rest"


def _ignore_sigint():
    signal.signal(signal.SIGINT, signal.SIG_IGN)


def _progress(total, done, enabled):
    try:
        from tqdm import tqdm
    except ImportError:  # the bar is a convenience: the study runs without it
        return None
    return tqdm(total=total, initial=done, unit="run", desc="study", file=sys.stderr,
                disable=not enabled, dynamic_ncols=True)


def _local(todo, workers):
    """(run, row) as each run ends: here when workers == 1, else on a process pool."""
    if workers == 1:
        for run in todo:
            yield run, run_one(run["spec"])
        return
    import concurrent.futures as cf
    import multiprocessing

    # spawned, not forked: a fresh interpreter per worker, whatever threads this one has
    pool = cf.ProcessPoolExecutor(max_workers=workers, mp_context=multiprocessing.get_context("spawn"),
                                  initializer=_ignore_sigint)
    try:
        futures = {pool.submit(run_one, run["spec"]): run for run in todo}
        for future in cf.as_completed(futures):
            yield futures[future], future.result()
    finally:
        # on SIGINT: the runs not started are dropped, the running ones end (at most `workers`)
        pool.shutdown(wait=True, cancel_futures=True)


def _dask(todo, client):
    """(run, row) as each run ends on the cluster. A worker lost mid-run: the scheduler runs its
    tasks again on another (Dask's own recovery)."""
    from distributed import as_completed

    futures = {}
    for run in todo:
        future = client.submit(run_one, run["spec"], key=f"omnicaster-run-{run['run_id']}",
                               pure=False)
        futures[future] = run
    try:
        for future in as_completed(list(futures)):
            yield futures[future], future.result()
    finally:
        client.cancel([f for f in futures if not f.done()])


def _connect(scheduler):
    """A client of the scheduler at `scheduler`. @raises StudyError when it cannot be reached
    (within CONNECT_TIMEOUT), ValueError for an address that is not one."""
    try:
        from distributed import Client
    except ImportError:
        raise StudyError("--scheduler needs Dask's distributed package (pip install distributed)") \
            from None
    try:
        return Client(scheduler, timeout=CONNECT_TIMEOUT)
    except OSError as e:
        raise StudyError(f"cannot reach the scheduler at {scheduler}: {e}") from None
    except ValueError as e:
        raise ValueError(f"scheduler: {e}") from None


def _check_out(out):
    """`out` is a folder or can be made one (no file on its path), its results.csv not a folder."""
    folder = os.path.abspath(out)
    while not os.path.exists(folder):
        folder = os.path.dirname(folder)
    if not os.path.isdir(folder):
        raise ValueError(f"out: {folder} is a file, not a folder")
    if os.path.isdir(os.path.join(out, "results.csv")):
        raise ValueError(f"out: {os.path.join(out, 'results.csv')} is a folder, not a file")


def run(plan, out="out/study", *, workers=None, client=None, scheduler=None, resume=False, progress=True):
    """Runs the plan (a path, a Plan or a dict) into `out`/results.csv (and `out`/plot.png) and
    returns its rows (dicts of column → text) in plan order. `workers`: processes of a local pool
    (1: in this process; default: the machine's cores); `client` (a distributed.Client) or
    `scheduler` (its address): on a Dask cluster instead. `resume`: keep the rows already in
    results.csv and run the rest. Everything is checked, and the scheduler reached, before
    anything is written in `out`.
    @raises PlanError for a bad plan, ValueError for another bad argument, StudyError when the
    study cannot start or go on, Interrupted on SIGINT (after writing what is done)."""
    import omnicaster

    if isinstance(plan, dict):
        plan = plan_from_dict(plan)
    elif not hasattr(plan, "runs"):
        plan = load_plan(plan)
    plan.check(omnicaster, omnicaster.asset_dir())
    runs = plan.runs(omnicaster.asset_dir())
    if client is None and scheduler is None:
        workers = max(1, os.cpu_count() or 1) if workers is None else workers
        if not isinstance(workers, int) or isinstance(workers, bool) or workers < 1:
            raise ValueError(f"workers: a whole number from 1, got {workers!r}")
    _check_out(out)
    results = Results(os.path.join(out, "results.csv"), plan.columns())
    done = results.read() if resume else {}
    todo = [r for r in runs if r["run_id"] not in done]
    own_client = _connect(scheduler) if client is None and scheduler is not None else None
    client = client or own_client
    stream = _dask(todo, client) if client is not None else _local(todo, workers)  # not begun
    bar = None
    try:
        os.makedirs(out, exist_ok=True)
        results.open(done if resume else None)
        bar = _progress(len(runs), len(runs) - len(todo), progress)
        for run_, row in stream:
            results.append({"run_id": run_["run_id"], **run_["columns"], **row})
            if bar is not None:
                bar.update(1)
    except KeyboardInterrupt:
        raise Interrupted(f"interrupted: {_rows_done(results, len(runs))}") from None
    except Exception as e:  # `out` not writable, a pool's process killed, a worker lost for good
        raise StudyError(f"{_one_line(e)}; {_rows_done(results, len(runs))}") from e
    finally:
        results.close()  # first: what is done is in results.csv, whatever comes next
        if bar is not None:
            bar.close()
        stream.close()
        if own_client is not None:
            own_client.close()
    order = [r["run_id"] for r in runs]
    results.finish(order)
    rows = results.read()
    x, y = plan.plot
    plot(os.path.join(out, "plot.png"), [rows[k] for k in order], plan.columns(), x, y,
         plan.series())
    return [dict(zip(plan.columns(), rows[k])) for k in order]
