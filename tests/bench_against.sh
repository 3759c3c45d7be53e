#!/usr/bin/env bash
# Two builds side by side, interleaved in one run: the figure-8 on paper-4-motors
# (omnicaster_bench_mujoco, one core) and `render` of figure8.toml at 1280x720 to PNG with the
# default panels and with all of them; medians of REPS and the ratios NEW / OLD.
#   git worktree add /tmp/old REV && cmake -S /tmp/old -B /tmp/old/build -DCMAKE_BUILD_TYPE=Release
#   cmake --build /tmp/old/build -j2 --target omnicaster omnicaster_bench_mujoco
#   tests/bench_against.sh /tmp/old/build build [REPS]
set -euo pipefail
old=$1 new=$2 reps=${3:-3}
here=$(cd "$(dirname "$0")/.." && pwd)
script="$here/assets/demos/figure8.toml"
all=wheels,ellipses,ellipsoids,polar,design,controller,timeseries,status,motors,capacity,plan
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT

steps() {  # steps/s of the figure-8 on motors
  taskset -c 1 "$1/tests/omnicaster_bench_mujoco" --benchmark_filter='BM_Figure8BulletMotors/' \
    --benchmark_format=json 2>/dev/null | python3 -c 'import json,sys; print(json.load(sys.stdin)["benchmarks"][0]["steps_per_second"])'
}
fps() {  # frames/s of the render; $2: extra options
  rm -rf "$out/frames"
  # shellcheck disable=SC2086
  "$1/app/omnicaster" render --script "$script" --out "$out/frames" --size 1280x720 $2 --json |
    python3 -c 'import json,sys; print(json.load(sys.stdin)["frames_per_second"])'
}
for k in $(seq "$reps"); do
  for side in old new; do
    dir=${!side}
    echo "$side steps $(steps "$dir")" >> "$out/log"
    echo "$side default $(fps "$dir" "")" >> "$out/log"
    echo "$side all $(fps "$dir" "--panels $all")" >> "$out/log"
  done
done
python3 - "$out/log" <<'PY'
import statistics, sys
rows = [line.split() for line in open(sys.argv[1])]
med = {(s, k): statistics.median(float(v) for s2, k2, v in rows if (s2, k2) == (s, k))
       for s, k, _ in rows}
for k, unit in (("steps", "steps/s, figure-8 on paper-4-motors"), ("default", "frames/s, default panels"),
                ("all", "frames/s, all panels")):
    print(f"{unit}: old {med['old', k]:.1f}, new {med['new', k]:.1f}, {med['new', k] / med['old', k]:.2f}x")
PY
