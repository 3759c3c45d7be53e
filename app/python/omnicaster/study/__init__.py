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

__all__ = ["run", "load_plan", "plan_from_dict", "PlanError", "Interrupted", "FIGURES", "run_one"]


class Interrupted(Exception):
    """SIGINT stopped the study; the rows done are in results.csv (--resume finishes it)."""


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


def run(plan, out="out/study", *, workers=None, client=None, scheduler=None, resume=False, progress=True):
    """Runs the plan (a path, a Plan or a dict) into `out`/results.csv (and `out`/plot.png) and
    returns its rows (dicts
    of column → text) in plan order. `workers`: processes of a local pool (1: in this process;
    default: the machine's cores); `client` (a distributed.Client) or `scheduler` (its address):
    on a Dask cluster instead. `resume`: keep the rows already in results.csv and run the rest.
    @raises PlanError for a bad plan, Interrupted on SIGINT (after writing what is done)."""
    import omnicaster

    if isinstance(plan, dict):
        plan = plan_from_dict(plan)
    elif not hasattr(plan, "runs"):
        plan = load_plan(plan)
    plan.check(omnicaster, omnicaster.asset_dir())
    runs = plan.runs(omnicaster.asset_dir())
    columns = ["run_id", "robot", "script", "world", "fault", *plan.keys, *FIGURES, "error"]
    os.makedirs(out, exist_ok=True)
    results = Results(os.path.join(out, "results.csv"), columns)
    done = results.read() if resume else {}
    seen = set()
    todo = []
    for r in runs:
        if r["run_id"] not in done and r["run_id"] not in seen:
            todo.append(r)
        seen.add(r["run_id"])
    results.open(done)

    own_client = None
    if client is None and scheduler is not None:
        from distributed import Client

        client = own_client = Client(scheduler, timeout="20s")
    if client is None and workers is None:
        workers = max(1, os.cpu_count() or 1)
    if client is None and (not isinstance(workers, int) or workers < 1):
        raise ValueError(f"workers: a whole number from 1, got {workers!r}")
    stream = _dask(todo, client) if client is not None else _local(todo, workers)
    bar = _progress(len(seen), len(seen) - len(todo), progress)
    try:
        for run_, row in stream:
            results.append({"run_id": run_["run_id"], **run_["columns"], **row})
            if bar is not None:
                bar.update(1)
    except KeyboardInterrupt:
        results.close()
        raise Interrupted(f"interrupted: {len(results.read())} of {len(seen)} runs in "
                          f"{results.path}; --resume runs the rest") from None
    finally:
        if bar is not None:
            bar.close()
        stream.close()
        results.close()
        if own_client is not None:
            own_client.close()
    order = [r["run_id"] for r in runs]
    results.finish(order)
    rows = results.read()
    ordered = [dict(zip(columns, rows[k])) for k in dict.fromkeys(order)]
    x, y = plan.plot or ([plan.keys[0], "twist_rms_error.linear"] if plan.keys else
                         ["sim_seconds", "twist_rms_error.linear"])
    plot(os.path.join(out, "plot.png"), [rows[k] for k in dict.fromkeys(order)], columns, x, y,
         ["script", "world", "fault"])
    return ordered
