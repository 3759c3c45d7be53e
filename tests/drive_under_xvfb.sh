#!/usr/bin/env bash
# The interactive window end to end, under an Xvfb this test starts itself, driven by xdotool:
# record a drive (W 1 s, Q 1 s, F12, Esc), check the recording and the screenshot, simulate the
# recording (and the route beside it), replay it in the window at 20 and 60 fps (same final pose
# as simulate), make a route in the editor and drive it, press the
# view and control keys during a replay, interrupt a recording drive with SIGINT (the file is
# still written), and check `drive` without a display. Usage: drive_under_xvfb.sh OMNICASTER_BINARY WORK_DIR
set -euo pipefail
bin=$1
work=$2
demos=$(cd "$(dirname "$0")/../assets/demos" && pwd)
rm -rf "$work" && mkdir -p "$work" && cd "$work"
fail() { echo "FAIL: $*" >&2; exit 1; }

# a display of our own: Xvfb picks a free number and writes it to fd 3
exec 3> display.txt
Xvfb -displayfd 3 -screen 0 1600x900x24 -nolisten tcp >xvfb.log 2>&1 &
xvfb=$!
trap 'kill $xvfb 2>/dev/null || true' EXIT
for _ in $(seq 100); do [ -s display.txt ] && break; sleep 0.1; done
[ -s display.txt ] || fail "Xvfb did not start: $(cat xvfb.log)"
export DISPLAY=:$(head -1 display.txt)

# 1. drive and record: hold W 1 s, then Q 1 s, F12, Esc
"$bin" drive --record rec.toml --out shots --json >drive.json 2>drive.err &
app=$!
window=$(timeout 30 xdotool search --sync --name '^omnicaster$' | head -1) || fail "no window"
xdotool windowfocus --sync "$window"
sleep 1
xdotool keydown w; sleep 1; xdotool keyup w
xdotool keydown q; sleep 1; xdotool keyup q
sleep 0.3
xdotool key F12
sleep 0.5
xdotool key Escape
timeout 30 tail --pid=$app -f /dev/null || fail "the app did not quit on Esc"
wait $app || fail "drive exited with $?: $(cat drive.err)"

# 2. the recording has those events; the screenshot is a real frame
grep -q 'twist = \[0.4, 0.0, 0.0\]' rec.toml || fail "no forward twist in the recording"
grep -q 'twist = \[0.0, 0.0, 0.8\]' rec.toml || fail "no CCW twist in the recording"
grep -q 'screenshot = "shot-0001.png"' rec.toml || fail "no screenshot event"
python3 - shots/shot-0001.png <<'PY'
import struct, sys, zlib
data = open(sys.argv[1], "rb").read()
assert data[:8] == b"\x89PNG\r\n\x1a\n", "not a PNG"
pos, idat, size = 8, b"", None
while pos < len(data):
    n, kind = struct.unpack(">I4s", data[pos:pos + 8])
    body = data[pos + 8:pos + 8 + n]
    if kind == b"IHDR": size = struct.unpack(">II", body[:8])
    if kind == b"IDAT": idat += body
    pos += 12 + n
raw = zlib.decompress(idat)
w, h = size
stride = 3 * w + 1
# unfilter is not needed to count: sample the SUB-filtered rows' distinct bytes per row start
colours = set()
for y in range(0, h, 8):
    row = bytearray(raw[y * stride + 1:(y + 1) * stride])
    for i in range(3, len(row)):  # undo the SUB filter
        row[i] = (row[i] + row[i - 3]) & 255
    colours.update(bytes(row[i:i + 3]) for i in range(0, len(row), 24))
print(f"screenshot {w}x{h}, {len(colours)} distinct colours sampled")
assert (w, h) == (1280, 720), f"size {w}x{h}"
assert len(colours) > 200, "a blank or nearly blank frame"
PY

# 2b. the drive kept as a route beside it: it plans, and ends where the drive did
[ -f rec.route.toml ] || fail "no route beside the recording"
"$bin" plan --route rec.route.toml --json >rec_plan.json || fail "the recorded route does not plan"
python3 - <<'PY' || fail "the recorded route does not end where the drive did"
import json, tomllib
route = tomllib.load(open("rec.route.toml", "rb"))
end = json.load(open("drive.json"))["final_pose"]
last = route["waypoint"][-1]["pose"]
plan = json.load(open("rec_plan.json"))
print(f"recorded route: {len(route['waypoint'])} waypoints, planned {plan['time']:.2f} s")
assert route["waypoint"][0]["pose"] == [0.0, 0.0, 0.0]
assert abs(last[0] - end[0]) < 1e-3 and abs(last[1] - end[1]) < 1e-3
PY

# 3. simulating the recording ends ahead (+x) and rotated CCW
"$bin" simulate --script rec.toml --json >sim.json
python3 - <<'PY' || fail "simulated recording not ahead and CCW"
import json
x, y, theta = json.load(open("sim.json"))["final_pose"]
d = json.load(open("drive.json"))
print(f"final pose ({x:.4f}, {y:.4f}, {theta:.4f} rad); window: {d['frames_per_second_median']:.1f} frames/s median at 1280x720, {d['renderer']}")
assert x > 0.2 and theta > 0.3
assert max(abs(a - b) for a, b in zip(d["final_pose"], (x, y, theta))) <= 1e-9, "live != simulate"
PY

# 4. replay in the window at 20 and 60 fps (and through OSMesa at 30): the same final pose as
# simulate
for run in "20" "60" "30 --software"; do
  fps=${run%% *}
  extra=${run#"$fps"}
  # shellcheck disable=SC2086
  "$bin" drive --replay rec.toml --exit-when-done --max-fps $fps --speed 3 --json $extra \
    >replay$fps.json 2>replay$fps.err || fail "replay at $fps fps: $(cat replay$fps.err)"
  python3 - $fps <<'PY' || fail "replay at $1 fps differs from simulate"
import json, sys
s = json.load(open("sim.json"))["final_pose"]
r = json.load(open(f"replay{sys.argv[1]}.json"))
diff = max(abs(a - b) for a, b in zip(s, r["final_pose"]))
print(f"replay at {sys.argv[1]} fps ({r['renderer']}): {r['frames']} frames, |pose - simulate| = {diff:.1e}")
assert diff <= 1e-9
PY
done

# 5. keys during a window replay: C (camera) and F12 (screenshot) leave the replay playing; Tab
# (controller) and R (reset) take it over, then act; none of them ends the session
"$bin" drive --replay "$demos/figure8.toml" --record replay_keys.toml --out shots2 \
  >replay_keys.out 2>&1 &
app=$!
window=$(timeout 30 xdotool search --sync --name '^omnicaster$' | head -1) || fail "no window"
xdotool windowfocus --sync "$window"
sleep 3
for key in c F12 Tab r; do
  xdotool key $key
  sleep 1
  kill -0 $app 2>/dev/null || fail "the replay ended on key $key: $(cat replay_keys.out)"
done
xdotool key Escape
wait $app || fail "the replay exited with $?: $(cat replay_keys.out)"
grep -q 'camera = "fixed"' replay_keys.toml || fail "C in a replay was not recorded"
grep -q 'screenshot = "shot-0001.png"' replay_keys.toml || fail "F12 in a replay was not recorded"
[ -f shots2/shot-0001.png ] || fail "F12 in a replay wrote no screenshot"
grep -q 'controller = "operational_space"' replay_keys.toml || fail "Tab did not switch"
grep -q 'reset = true' replay_keys.toml || fail "R did not reset"
"$bin" simulate --script replay_keys.toml --json >/dev/null || fail "the replay's recording does not load"
echo "replay keys: C, F12, Tab, R kept the session; $(grep -c '^\[\[event\]\]' replay_keys.toml) events recorded"

# 6. Ctrl+C while driving: the recording is written, nothing lost
"$bin" drive --record interrupted.toml --out shots >interrupted.out 2>&1 &
app=$!
window=$(timeout 30 xdotool search --sync --name '^omnicaster$' | head -1) || fail "no window"
xdotool windowfocus --sync "$window"
sleep 0.5
xdotool keydown d; sleep 0.5
kill -INT $app
wait $app || fail "drive exited with $? on SIGINT: $(cat interrupted.out)"
xdotool keyup d
grep -q 'twist = \[0.0, -0.4, 0.0\]' interrupted.toml || fail "SIGINT lost the recording"
"$bin" simulate --script interrupted.toml --json >/dev/null || fail "the interrupted recording does not load"
echo "SIGINT: $(grep -c '^\[\[event\]\]' interrupted.toml) events recorded"

# 7a. the route editor: G, two clicks on the floor, Ctrl+S saves it, Enter plans and drives it
"$bin" drive --out routes --speed 2 --json >editor.json 2>editor.err &
app=$!
window=$(timeout 30 xdotool search --sync --name '^omnicaster$' | head -1) || fail "no window"
xdotool windowfocus --sync "$window"
sleep 1
xdotool key g; sleep 0.5
xdotool mousemove --window "$window" 500 200 click 1; sleep 0.3
xdotool mousemove --window "$window" 560 80 click 1; sleep 0.3
xdotool key ctrl+s; sleep 0.3
xdotool key Return; sleep 5
xdotool key Escape
wait $app || fail "the editor's drive exited with $?: $(cat editor.err)"
grep -q "route saved to routes/route-0001.toml" editor.err || fail "Ctrl+S saved no route: $(cat editor.err)"
grep -q "route: driving the plan" editor.err || fail "Enter drove no plan: $(cat editor.err)"
"$bin" plan --route routes/route-0001.toml --json >editor_plan.json || fail "the saved route does not plan"
python3 - <<'PY' || fail "the editor's route was not driven to its last waypoint"
import json, tomllib
route = tomllib.load(open("routes/route-0001.toml", "rb"))
end = json.load(open("editor.json"))["final_pose"]
last = route["waypoint"][-1]["pose"]
plan = json.load(open("editor_plan.json"))
d = ((last[0] - end[0]) ** 2 + (last[1] - end[1]) ** 2) ** 0.5
print(f"route editor: {len(route['waypoint'])} waypoints, planned {plan['time']:.2f} s, ended {1000 * d:.1f} mm from the last")
assert len(route["waypoint"]) == 3 and d < 0.01
PY

# 7. no display: one line, exit 2
set +e
env -u DISPLAY -u WAYLAND_DISPLAY "$bin" drive >nodisplay.out 2>nodisplay.err
code=$?
set -e
[ $code -eq 2 ] || fail "drive without a display exited $code"
grep -q "no display" nodisplay.err || fail "message: $(cat nodisplay.err)"
grep -q "omnicaster demo" nodisplay.err || fail "no suggestion: $(cat nodisplay.err)"
[ "$(wc -l <nodisplay.err)" -eq 1 ] || fail "not one line: $(cat nodisplay.err)"
echo "drive_under_xvfb: all checks passed"
