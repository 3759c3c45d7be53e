"""Benchmarks of the Python package (./run.sh bench; medians of 5, JSON in out/bench_python.json):
  - the figure-8 stepped from Python in chunks of 100 steps against `omnicaster simulate`, each
    pinned to one core (taskset -c 0);
  - a 128-run study (the figure-8 over 16 caster offsets and 8 wheel radii) on a pool of two
    workers against one (medians of 3, interleaved): each worker runs 64 or 128 rows, so that the study's own
    start-up (the interpreter, the workers' spawn, the plot: about a second) is amortised;
    reported whole and per worker.
    python3 tests/python/bench_python.py BUILD_DIR OUT.json"""

import json
import os
import statistics
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
FIGURE8 = os.path.normpath(os.path.join(HERE, "..", "..", "assets", "demos", "figure8.toml"))
REPETITIONS = 5

STEP_FROM_PYTHON = """
import sys, time, omnicaster
sim = omnicaster.Simulation(sys.argv[1], telemetry_every=0)
start = time.perf_counter()
while sim.step(100) == 100:
    pass
print(sim.steps / (time.perf_counter() - start))
"""


def cli_rate(binary):
    out = subprocess.run(["taskset", "-c", "0", binary, "simulate", "--script", FIGURE8, "--json"],
                         capture_output=True, text=True, check=True).stdout
    summary = json.loads(out)
    return summary["steps"] / summary["wall_seconds"]


def python_rate(env):
    out = subprocess.run(["taskset", "-c", "0", sys.executable, "-c", STEP_FROM_PYTHON, FIGURE8],
                         capture_output=True, text=True, check=True, env=env).stdout
    return float(out)


STUDY_OFFSETS = [0.005 * k for k in range(1, 17)]
STUDY_RADII = [0.04, 0.045, 0.05, 0.055, 0.06, 0.065, 0.07, 0.075]
STUDY_RUNS = len(STUDY_OFFSETS) * len(STUDY_RADII)
STUDY_REPETITIONS = 3


def study_rate(workers, env):
    """Runs a second of the whole study (`python3 -m omnicaster.study`, its start and plot
    included)."""
    with tempfile.TemporaryDirectory() as folder:
        path = os.path.join(folder, "plan.toml")
        with open(path, "w") as f:
            f.write(f'robot = "paper-4"\nscripts = ["{FIGURE8}"]\n[grid]\n'
                    f'"geometry.caster_offset" = {STUDY_OFFSETS}\n'
                    f'"geometry.wheel_radius" = {STUDY_RADII}\n')
        start = time.perf_counter()
        subprocess.run([sys.executable, "-m", "omnicaster.study", path, "--out", folder,
                        "--workers", str(workers)], check=True, env=env, capture_output=True)
        return STUDY_RUNS / (time.perf_counter() - start)


def main():
    build, out_path = sys.argv[1], sys.argv[2]
    env = dict(os.environ, PYTHONPATH=os.path.join(build, "python"))
    binary = os.path.join(build, "app", "omnicaster")
    cli = [cli_rate(binary) for _ in range(REPETITIONS)]
    py = [python_rate(env) for _ in range(REPETITIONS)]
    one, two = [], []
    for _ in range(STUDY_REPETITIONS):  # interleaved: the machine's drift hits both alike
        one.append(study_rate(1, env))
        two.append(study_rate(2, env))
    result = {
        "figure8_steps_per_second": {"cli_median": statistics.median(cli),
                                     "python_chunks_of_100_median": statistics.median(py),
                                     "python_over_cli": statistics.median(py) / statistics.median(cli),
                                     "cli": cli, "python": py},
        "study_runs_per_second": {"runs": STUDY_RUNS,
                                  "one_worker_median": statistics.median(one),
                                  "two_workers_median": statistics.median(two),
                                  "two_workers_per_worker": statistics.median(two) / 2,
                                  "two_over_one": statistics.median(two) / statistics.median(one),
                                  "one_worker": one, "two_workers": two},
    }
    os.makedirs(os.path.dirname(os.path.abspath(out_path)), exist_ok=True)
    with open(out_path, "w") as f:
        json.dump(result, f, indent=2)
    print(json.dumps({k: {kk: vv for kk, vv in v.items() if not isinstance(vv, list)}
                      for k, v in result.items()}, indent=2))


if __name__ == "__main__":
    main()
