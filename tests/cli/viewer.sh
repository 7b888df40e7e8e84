#!/usr/bin/env bash
# The viewer under Xvfb: --screenshot equals the headless GL render of the same view, and
# scripted mouse and keys (xdotool) move the camera and the light as libg3x's conventions say.
# Usage: viewer.sh ILLUM SOURCE_DIR SCRATCH_DIR
set -u
illum=$1 src=$2 tmp=$3
rm -rf "$tmp" && mkdir -p "$tmp" && cd "$tmp"
for tool in Xvfb xdotool python3; do
  command -v $tool >/dev/null || { echo "SKIP: $tool not installed"; exit 77; }
done
fail=0
scene="$src/scenes/primitives.json"

# No display: one line suggesting `illum render`.
env -u DISPLAY -u WAYLAND_DISPLAY "$illum" view "$scene" 2>err.txt; rc=$?
[ $rc = 1 ] && [ "$(wc -l <err.txt)" = 1 ] && grep -q "illum render" err.txt \
  || { echo "FAIL: no-display message (rc $rc)"; cat err.txt; fail=1; }

# A private X server for this test.
source "$src/tests/cli/common.bash"
start_xvfb 90 130 1400x800x24
export DISPLAY=:$disp

# 1. --frames N --screenshot: the 3D view alone, equal to the headless render.
"$illum" view "$scene" --width 320 --height 240 --frames 5 --screenshot view.png || { echo "FAIL: view --screenshot"; fail=1; }
"$illum" render "$scene" --renderer gl --width 320 --height 240 -o gl.png -q
"$illum" render "$scene" --width 320 --height 240 -o cpu.png -q
PYTHONPATH="$src/tests/cli" python3 - view.png gl.png cpu.png <<'PY' || fail=1
import sys
from png import read
v, g, c = read(sys.argv[1]), read(sys.argv[2]), read(sys.argv[3])
if (v[0], v[1]) != (320, 240): print("FAIL: screenshot size", v[:2]); sys.exit(1)
if v[2] != g[2]: print("FAIL: screenshot differs from the headless GL render"); sys.exit(1)
ok = sum(1 for y in range(240) for x in range(960) if abs(v[2][y][x] - c[2][y][x]) <= 3) / (240*960)
if ok < 0.99: print("FAIL: screenshot vs CPU render", ok); sys.exit(1)
print("ok: screenshot equals the headless render; %.4f of channels within 3/255 of the CPU image" % ok)
PY

# 2. Scripted input.
"$illum" view "$scene" --width 400 --height 300 --print-state >state.json 2>view.log &
viewer=$!
# Input once the window is mapped: the X server queues the events in order, and the viewer
# handles them in that order whenever it polls (no pause is needed between them).
wid=$(wait_window "illum view")
[ -n "$wid" ] || { echo "FAIL: viewer window did not appear"; cat view.log; kill $viewer; exit 1; }
xdotool mousemove --window $wid 200 150
xdotool mousedown 1
for k in 1 2 3 4 5; do xdotool mousemove --window $wid $((200 + 20*k)) $((150 + 10*k)); done
xdotool mouseup 1                                 # drag (+100, +50): θ −0.5, φ +0.25
xdotool click 4                                   # wheel up: dist × 1.05
xdotool key x; xdotool key x; xdotool key shift+y; xdotool key shift+z  # light −0.25 x, +0.125 y, +0.125 z
xdotool key Tab; xdotool key ctrl+r; xdotool key ctrl+w; xdotool key question
xdotool key ctrl+p                                # PNG snapshot named like libg3x's
# Written after the frame that follows the key: the events before it were handled too.
wait_for 30 compgen -G "primitives-*.00.png" >/dev/null || { echo "FAIL: no snapshot after ctrl+p"; fail=1; }
xdotool key ctrl+q
wait_exit $viewer || { echo "FAIL: ctrl+q did not quit"; kill $viewer; fail=1; }
wait $viewer; rc=$?
[ $rc = 0 ] || { echo "FAIL: viewer exit code $rc"; cat view.log; fail=1; }
python3 - state.json "$scene" <<'PY' || fail=1
import json, math, sys
s = json.load(open(sys.argv[1])); scene = json.load(open(sys.argv[2]))
p = scene["camera"]["position"]; t = scene["camera"].get("target", [0, 0, 0])
d = [p[i] - t[i] for i in range(3)]; dist = math.sqrt(sum(x*x for x in d))
theta0 = math.atan2(d[1], d[0]); phi0 = math.asin(d[2] / dist)
c = s["camera"]; bad = []
def near(a, b, eps=1e-3): return abs(a - b) <= eps
if not near(c["theta"], theta0 - 0.005 * 100): bad.append("theta %f, expected %f" % (c["theta"], theta0 - 0.5))
if not near(c["phi"], phi0 + 0.005 * 50): bad.append("phi %f, expected %f" % (c["phi"], phi0 + 0.25))
if not near(c["dist"], dist * 1.05): bad.append("dist %f, expected %f" % (c["dist"], dist * 1.05))
l0 = scene["lights"][0]["position"]; l = s["lights"][0]
exp = [l0[0] - 0.25, l0[1] + 0.125, l0[2] + 0.125]
if any(not near(l[i], exp[i]) for i in range(3)): bad.append("light %s, expected %s" % (l, exp))
for key, want in (("wireframe", True), ("axes", True), ("help", True)):
    if s[key] != want: bad.append("%s %s" % (key, s[key]))
if s["background"] != [1.0, 1.0, 1.0]: bad.append("ctrl+w background %s" % s["background"])
if bad: print("FAIL: " + "; ".join(bad)); sys.exit(1)
print("ok: drag, wheel, x/X y/Y z/Z, TAB, ctrl+r, ctrl+w, ? behave as libg3x's")
PY
# 3. The scene file reloads when it changes on disk (the light moves in the file).
cat > live.json <<'JSON'
{"lights": [{"position": [5, 5, 5]}], "objects": [{"shape": "sphere"}]}
JSON
"$illum" view live.json --width 200 --height 150 --print-state >live-state.json 2>live.log &
viewer=$!
wid=$(wait_window "illum view - live")
[ -n "$wid" ] || { echo "FAIL: the live viewer's window did not appear"; cat live.log; fail=1; }
# Saved half-written: the viewer says why and keeps the last good scene (it looks at the file
# twice a second; the line it writes is the condition waited on, 30 s at most).
printf '{"lights": [{"position": [9, 9' > live.json
wait_for 30 grep -q "reload failed, the last good scene stays: live.json:1:" live.log \
  && echo "ok: a half-written scene file is refused with its place, the last good scene stays" \
  || { echo "FAIL: no reload error for a half-written file"; cat live.log; fail=1; }
cat > live.json <<'JSON'
{"lights": [{"position": [1, 2, 3]}], "objects": [{"shape": "sphere"}]}
JSON
wait_for 30 grep -q "illum view: reloaded live.json" live.log || { echo "FAIL: no reload line"; cat live.log; fail=1; }
xdotool mousemove --window "$wid" 50 50; xdotool key ctrl+q
wait_exit $viewer || { echo "FAIL: ctrl+q did not quit the live viewer"; kill $viewer 2>/dev/null; fail=1; }
wait $viewer
python3 -c "import json,sys; s=json.load(open('live-state.json')); sys.exit(0 if s['lights']==[[1.0,2.0,3.0]] else 1)" \
  && echo "ok: the scene reloads when its file changes" || { echo "FAIL: reload"; cat live-state.json; fail=1; }
ls primitives-*.00.png >/dev/null 2>&1 && echo "ok: ctrl+p wrote $(ls primitives-*.png)" \
  || { echo "FAIL: ctrl+p snapshot named <name>-YYMMDD-HHMM.NN.png"; ls; fail=1; }
exit $fail
