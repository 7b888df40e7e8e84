#!/usr/bin/env bash
# The libg3x layer: course-style programs build with pkg-config as C99, C11 and C++, run
# headless (G3X_SNAPSHOT, G3X_FRAMES) and draw what libg3x's fixed-function lighting draws
# (against illum's own GL renderer, per vertex, opengl model), and with G3X_MODEL=course the
# course model's picture (against the CPU renderer); misuse gives libg3x's kind of message.
# Usage: g3x.sh ILLUM SOURCE_DIR SCRATCH_DIR
set -u
illum=$1 src=$2 tmp=$3
build=$(dirname "$illum")
rm -rf "$tmp" && mkdir -p "$tmp" && cd "$tmp"
fail=0
source "$src/tests/cli/common.bash"
flags=$(g3x_flags "$build") || { echo "FAIL: pkg-config g3x"; exit 1; }
progs="$src/tests/g3x/programs"
for std in c99 c11; do
  cc -std=$std -Wall -Wextra -Werror "$progs/sphere.c" $flags -o sphere_$std || { echo "FAIL: sphere.c as $std"; fail=1; }
  cc -std=$std -Wall -Wextra -Werror "$progs/scene6e.c" $flags -o scene6e_$std || { echo "FAIL: scene6e.c as $std"; fail=1; }
done
c++ -std=c++17 -Wall -Wextra -Werror "$progs/sphere_cpp.cpp" $flags -o sphere_cpp || { echo "FAIL: sphere_cpp.cpp as C++"; fail=1; }
cc -std=c99 "$progs/misuse.c" $flags -o misuse || { echo "FAIL: misuse.c"; fail=1; }
cc -std=c99 -Wall -Wextra -Werror "$progs/teapot.c" $flags -o teapot || { echo "FAIL: teapot.c"; fail=1; }
# Every declared function and macro of the math and colour headers, as C99 and C11.
for std in c99 c11; do
  cc -std=$std -Wall -Wextra -Werror -c "$src/tests/g3x/c_api_check.c" $flags -o c_api_$std.o \
    || { echo "FAIL: c_api_check.c as $std"; fail=1; }
done
[ $fail = 0 ] || exit 1

# Headless pictures, the window's size.
G3X_SNAPSHOT=ff.png ./sphere_c99 || { echo "FAIL: headless run"; fail=1; }
G3X_SNAPSHOT=ff_c11.png ./sphere_c11 && G3X_SNAPSHOT=ff_cpp.png ./sphere_cpp || fail=1
G3X_MODEL=course G3X_SNAPSHOT=course.png ./sphere_c99 || fail=1
G3X_SNAPSHOT=teapot.png ./teapot || { echo "FAIL: teapot run"; fail=1; }
G3X_SNAPSHOT=e1.png G3X_FRAMES=3 ./scene6e_c99 && G3X_SNAPSHOT=e2.png G3X_FRAMES=3 ./scene6e_c11 || fail=1
cmp -s ff.png ff_c11.png && cmp -s ff.png ff_cpp.png || { echo "FAIL: C99, C11 and C++ builds differ"; fail=1; }
cmp -s e1.png e2.png || { echo "FAIL: the 6e program differs between C99 and C11"; fail=1; }
cat > sphere.json <<'JSON'
{"camera": {"position": [5,5,5]}, "lights": [{"position": [5,5,5]}],
 "objects": [{"shape": "sphere", "radius": 1, "resolution": 64,
   "material": {"color": [1,0,0], "ambi": 0.1, "diff": 0.5, "spec": 0.5, "shine": 0.8}}]}
JSON
"$illum" render sphere.json --width 400 --height 300 --renderer gl --shading per-vertex --model opengl -o ref_ff.png -q
"$illum" render sphere.json --width 400 --height 300 -o ref_course.png -q
PYTHONPATH="$src/tests/cli" python3 - <<'PY' || fail=1
import sys
from png import read, compare
def within(a, b, tol=3):
    A, B = read(a), read(b)
    if A[:2] != B[:2]: return 0.0, "sizes %s %s" % (A[:2], B[:2])
    return compare(A, B, tol)[1], ""
bad = []
f, why = within("ff.png", "ref_ff.png")
if f < 0.99: bad.append("fixed-function vs illum opengl per vertex: %.4f %s" % (f, why))
c, why = within("course.png", "ref_course.png")
if c < 0.99: bad.append("G3X_MODEL=course vs illum course: %.4f %s" % (c, why))
e = read("e1.png")  # scene6e prints "angle 30" at (10, 12) from the bottom-left, in white
white = sum(1 for y in range(e[1] - 24, e[1] - 8) for x in range(10, 90)
            if min(e[2][y][3*x:3*x+3]) > 200)
if white < 20: bad.append("g3x_Print drew no text (%d white pixels)" % white)
t = read("teapot.png")  # the teapot covers a good part of the picture, and its colour is orange
lit = sum(1 for y in range(t[1]) for x in range(t[0]) if t[2][y][3*x] > 60 and t[2][y][3*x+2] < t[2][y][3*x])
if lit < 0.1 * t[0] * t[1]: bad.append("glutSolidTeapot drew too little (%d pixels)" % lit)
d, _ = within("ff.png", "course.png", 0)
if d > 0.99: bad.append("G3X_MODEL=course changed nothing")
if bad: print("FAIL: " + "; ".join(bad)); sys.exit(1)
print("ok: fixed function %.4f, course model %.4f of pixels within 3/255 of illum's renders" % (f, c))
PY

# Installed (cmake --install, what make install runs) into a prefix: the relocatable g3x.pc
# there builds the same program, which draws the same picture.
if cmake --install "$build" --prefix "$tmp/prefix" >install.log 2>&1; then
  iflags=$(g3x_flags "$tmp/prefix/lib/pkgconfig" "$build")
  cc -std=c99 -Wall -Wextra -Werror "$progs/sphere.c" $iflags -o sphere_installed || { echo "FAIL: build against the installed g3x.pc"; fail=1; }
  ldd sphere_installed | grep -q "$tmp/prefix/lib/pkgconfig/../../lib/libg3x.so" || { echo "FAIL: not linked with the installed libg3x.so"; ldd sphere_installed; fail=1; }
  G3X_SNAPSHOT=installed.png ./sphere_installed && cmp -s installed.png ff.png || { echo "FAIL: the installed build draws differently"; fail=1; }
  [ -e "$tmp/prefix/bin/illum" ] && [ -e "$tmp/prefix/include/g3x/GL/glut.h" ] || { echo "FAIL: install layout"; fail=1; }
else
  echo "FAIL: cmake --install"; cat install.log; fail=1
fi

# Misuse: messages, no crash, the program still runs.
G3X_SNAPSHOT=m.png ./misuse 2>err.txt; rc=$?
[ $rc = 0 ] && [ -s m.png ] || { echo "FAIL: misuse program exit $rc"; fail=1; }
for msg in "g3x_SetAnimFunction: NULL function" "key 'x' is reserved" "key 'k' is already used" \
           "NULL variable for \"bad\"" "g3x_SetDrawFunction: called after g3x_MainStart"; do
  grep -qF "$msg" err.txt || { echo "FAIL: no message \"$msg\""; cat err.txt; fail=1; }
done
G3X_SNAPSHOT=x.png G3X_FRAMES=zero ./sphere_c99 2>err.txt && { echo "FAIL: bad G3X_FRAMES accepted"; fail=1; }
G3X_SNAPSHOT=x.png G3X_FRAMES=-2 ./sphere_c99 2>/dev/null && { echo "FAIL: G3X_FRAMES=-2 accepted"; fail=1; }
grep -q G3X_FRAMES err.txt || { echo "FAIL: G3X_FRAMES message"; fail=1; }
env -u DISPLAY -u WAYLAND_DISPLAY ./sphere_c99 2>err.txt && { echo "FAIL: ran without a display"; fail=1; }
grep -q "G3X_SNAPSHOT" err.txt || { echo "FAIL: the no-display message should suggest G3X_SNAPSHOT"; cat err.txt; fail=1; }

# The rest of the API, checked from inside a program (C99 and as C++), and the 6e text box's
# colours read back: libg3x's G3Xrb = (.50, .12, .12) inside, a white border of 2 pixels.
cc -std=c99 -Wall -Wextra -Werror "$progs/api_more.c" $flags -o api_more || { echo "FAIL: api_more.c as C99"; fail=1; }
c++ -x c++ -std=c++17 -Wall -Wextra -Werror "$progs/api_more.c" -x none $flags -o api_more_cpp \
  || { echo "FAIL: api_more.c as C++"; fail=1; }
for p in api_more api_more_cpp; do
  [ -x $p ] || continue
  rm -f apisnap-*.png
  G3X_SNAPSHOT=$p.png G3X_FRAMES=2 ./$p >$p.txt 2>$p.err || { echo "FAIL: $p exit"; cat $p.err; fail=1; }
  grep FAIL $p.txt && fail=1
  grep -q "0 failure" $p.txt || { echo "FAIL: $p did not finish"; cat $p.txt; fail=1; }
  grep -q 'format "gif" is not supported' $p.err || { echo "FAIL: $p: no message for gif"; fail=1; }
  PYTHONPATH="$src/tests/cli" python3 - $p.png apisnap-*.00.png <<'PY' || fail=1
import sys
from png import read
w, h, rows = read(sys.argv[1])[:3]
px = lambda x, y: tuple(rows[h - 1 - y][3 * x:3 * x + 3])  # (x, y) from the bottom left
bad = []
# g3x_StaticTextBox(20, 40, margin 6, white, G3Xrb, border 2): baseline 4 below y = 36, the box
# from x = 20 - 8 and y = 36 - 4 (descent) - 8 upwards.
if px(15, 27) != (128, 31, 31): bad.append("box background %s, not G3Xrb (128, 31, 31)" % (px(15, 27),))
if px(12, 24) != (255, 255, 255) or px(13, 30) != (255, 255, 255): bad.append("box border %s" % (px(12, 24),))
if px(5, 5) != (0, 0, 0): bad.append("outside the box %s" % (px(5, 5),))
# The 6e text, right-aligned at x = 310, in yellow: some (255, 255, 0) pixels left of it.
yellow = sum(1 for y in range(h - 60, h - 10) for x in range(200, 312) if px(x, y) == (255, 255, 0))
if yellow < 30: bad.append("g3x_StaticPrint drew %d yellow pixels" % yellow)
sw, sh = read(sys.argv[2])[:2]
if (sw, sh) != (64, 32): bad.append("g3x_Snapshot(png, 64, 32) wrote %dx%d" % (sw, sh))
if bad: print("FAIL: api_more: " + "; ".join(bad)); sys.exit(1)
PY
done

# The exit function also runs when the program calls exit() itself (libg3x 6e registers it
# with atexit), once.
cat > exits.c <<'C'
#include <g3x.h>
static void quit(void) { printf("quit ran\n"); }
static void init(void) { exit(3); }
static void draw(void) {}
int main(int argc, char** argv) {
  (void)argc;
  g3x_InitWindow(*argv, 64, 64);
  g3x_SetInitFunction(init);
  g3x_SetDrawFunction(draw);
  g3x_SetExitFunction(quit);
  return g3x_MainStart();
}
C
cc -std=c99 -Wall -Wextra -Werror exits.c $flags -o exits || { echo "FAIL: exits.c"; fail=1; }
G3X_SNAPSHOT=exits.png ./exits >exits.txt; rc=$?
[ $rc = 3 ] && [ "$(grep -c 'quit ran' exits.txt)" = 1 ] && [ ! -e exits.png ] \
  || { echo "FAIL: exit() in init: rc $rc, exit function ran $(grep -c 'quit ran' exits.txt) time(s)"; fail=1; }

# g3x_Quit() from anim, headless: the run ends after that step, the last frame drawn saved,
# the exit function run once, exit code 0.
cat > quits.c <<'C'
#include <g3x.h>
static int steps = 0;
static void quit(void) { printf("quit after %d steps\n", steps); }
static void anim(void) { if (++steps == 3) g3x_Quit(); }
static void draw(void) { g3x_Material(G3Xr, .2, .6, .4, .5, 1.); glutSolidSphere(1., 24, 12); }
int main(int argc, char** argv) {
  (void)argc;
  g3x_InitWindow(*argv, 64, 48);
  g3x_SetAnimFunction(anim);
  g3x_SetDrawFunction(draw);
  g3x_SetExitFunction(quit);
  return g3x_MainStart();
}
C
cc -std=c99 -Wall -Wextra -Werror quits.c $flags -o quits || { echo "FAIL: quits.c"; fail=1; }
G3X_SNAPSHOT=quits.png G3X_FRAMES=10 ./quits >quits.txt; rc=$?
[ $rc = 0 ] && [ -s quits.png ] && [ "$(cat quits.txt)" = "quit after 3 steps" ] \
  || { echo "FAIL: g3x_Quit in anim, headless: rc $rc, $(cat quits.txt), $(ls quits.png 2>&1)"; fail=1; }
# G3X_FRAMES unset or 0: one draw, no anim (libg3x's opening picture: it starts paused).
for frames in unset 0; do
  if [ $frames = unset ]; then G3X_SNAPSHOT=quits0.png ./quits >quits0.txt; rc=$?
  else G3X_SNAPSHOT=quits0.png G3X_FRAMES=0 ./quits >quits0.txt; rc=$?; fi
  [ $rc = 0 ] && [ -s quits0.png ] && [ "$(cat quits0.txt)" = "quit after 0 steps" ] \
    || { echo "FAIL: G3X_FRAMES $frames: rc $rc, $(cat quits0.txt)"; fail=1; }
done

# G3X_COMPAT=6d reproduces libg3x 6d's quirks; by default the calls do what they say.
cc -std=c99 -Wall -Wextra -Werror "$progs/compat6d.c" $flags -o compat6d || { echo "FAIL: compat6d.c"; fail=1; }
G3X_SNAPSHOT=c0.png ./compat6d >compat_default.txt && G3X_COMPAT=6d G3X_SNAPSHOT=c6.png ./compat6d >compat_6d.txt || fail=1
python3 - compat_default.txt compat_6d.txt <<'PY' || fail=1
import math, sys
def read(f):
    return {l.split()[0]: [float(x) for x in l.split()[1:]] for l in open(f) if l.strip()}
d, c = read(sys.argv[1]), read(sys.argv[2])
s = 10 / math.sqrt(2)  # the default light (pi/4, pi/4, 10): (5, 5, 7.0711)
want_default = {"light-after-main": [1, 2, 3], "camera-cartesian": [5, 2, 3], "camera-theta":
                [math.sqrt(38) * math.cos(1.0) * math.sqrt(29 / 38), math.sqrt(38) * math.sin(1.0) * math.sqrt(29 / 38), 3],
                "light-cartesian": [1, 5, 4], "gl-light-ambient": [0.25, 0.5, 0.75]}
# 6d: the light re-placed from its spherical coordinates in MainStart; the Cartesian setters
# re-place from theta = atan(x/y) (x and y swap); SetCameraTheta only stores; the colour set in
# init() never reaches GL (white stays).
want_6d = {"light-after-main": [5, 5, s], "camera-cartesian": [2, 5, 3], "camera-theta": [2, 5, 3],
           "light-cartesian": [5, 1, 4], "gl-light-ambient": [1, 1, 1]}
bad = []
for name, got, want in (("default", d, want_default), ("6d", c, want_6d)):
    for k, v in want.items():
        if k not in got or any(abs(a - b) > 2e-3 for a, b in zip(got[k], v)):
            bad.append("%s %s: %s, not %s" % (name, k, got.get(k), [round(x, 4) for x in v]))
if bad: print("FAIL: G3X_COMPAT: " + "; ".join(bad)); sys.exit(1)
PY
G3X_COMPAT=5.0 G3X_SNAPSHOT=c5.png ./compat6d >/dev/null 2>compat_bad.txt
grep -q 'G3X_COMPAT must be "6d"' compat_bad.txt || { echo "FAIL: no message for G3X_COMPAT=5.0"; fail=1; }

# The window under Xvfb: libg3x's mouse and keys, a key action, a snapshot, ESC runs exit().
if command -v Xvfb >/dev/null && command -v xdotool >/dev/null; then
  cc -std=c99 "$progs/interactive.c" $flags -o interactive || { echo "FAIL: interactive.c"; exit 1; }
  start_xvfb 131 170 1024x768x24
  DISPLAY=:$disp ./interactive >state.txt 2>win.log &
  prog=$!
  # Input once the window is mapped and shown: the X server queues the events in order and
  # the program handles them in that order whenever it polls.
  wid=$(DISPLAY=:$disp wait_window "^interactive$")
  if [ -z "$wid" ]; then echo "FAIL: the g3x window did not appear"; cat win.log; fail=1; kill $prog 2>/dev/null; else
    export DISPLAY=:$disp
    xdotool mousemove --window $wid 200 150
    xdotool mousedown 1
    for k in 1 2 3 4; do xdotool mousemove --window $wid $((200 + 10*k)) $((150 - 10*k)); done
    xdotool mouseup 1                                  # drag (+40, −40): θ −0.2, φ −0.2
    xdotool click 5                                    # wheel down: dist ÷ 1.05
    xdotool key X; xdotool key X; xdotool key z        # light +0.25 x, −0.125 z
    xdotool key n; xdotool key n; xdotool key n        # the key action, 3 times
    xdotool key ctrl+w; xdotool key ctrl+p
    # The snapshot is written in the frame after the key: the events before it were handled.
    wait_for 30 compgen -G "interactive-*.png" >/dev/null || { echo "FAIL: no snapshot after ctrl+p"; fail=1; }
    xdotool key question                               # the ? panel over the drawing area
    # Captured once it shows (a loaded machine, or the sanitizer build, redraws late), 30 s at most.
    help_shown() {
      import -window $wid help.png 2>/dev/null || { echo "no screenshot (imagemagick's import)"; return 0; }
      convert help.png -depth 8 help.ppm 2>/dev/null && PYTHONPATH="$src/tests/cli" python3 -c \
        "import sys; from png import read_ppm, pixel; sys.exit(pixel(read_ppm('help.ppm'), 30, 285) == (255, 255, 255))"
    }
    wait_for 30 help_shown
    xdotool key question
    # The controls' strip at the right of the 400x300 drawing area: the "level" scrollbar
    # (clicked near its right end) and the "flag" switch.
    # (Dear ImGui sees a click over the frames that follow it, and ESC would end the loop
    # first: these pauses pace the widgets' frames; they do not wait for the window.)
    xdotool mousemove --window $wid 560 36 click 1; sleep 0.3
    xdotool mousemove --window $wid 417 59 click 1; sleep 0.3
    xdotool mousemove --window $wid 486 82 click 1; sleep 0.3   # the middle of "curve" (mf = 2)
    xdotool mousemove --window $wid 200 150
    xdotool key Escape
    wait_exit $prog || { echo "FAIL: ESC did not quit"; kill $prog; fail=1; }
    wait $prog
    unset DISPLAY
    python3 - state.txt <<'PY' || fail=1
import math, sys
vals = {}
for line in open(sys.argv[1]):
    w = line.split()
    for i in range(0, len(w) - 1, 2): vals[w[i]] = w[i + 1]
    if w and w[0] == "light" and not w[1].startswith("("): vals["light"] = [float(x) for x in w[1:4]]
bad = []
near = lambda a, b: abs(float(a) - b) < 1e-3
if not near(vals.get("theta", 0), 0.25 * math.pi - 0.2): bad.append("theta " + str(vals.get("theta")))
if not near(vals.get("phi", 0), 0.25 * math.pi - 0.2): bad.append("phi " + str(vals.get("phi")))
if not near(vals.get("dist", 0), 8.0 / 1.05): bad.append("dist " + str(vals.get("dist")))
if vals.get("light") != [5.25, 5.0, 4.875]: bad.append("light %s" % vals.get("light"))
if vals.get("bkg") != "1.000": bad.append("ctrl+w bkg " + str(vals.get("bkg")))
if vals.get("presses") != "3": bad.append("key action presses " + str(vals.get("presses")))
if not float(vals.get("level", 0)) > 0.9: bad.append("scrollbar level " + str(vals.get("level")))
if vals.get("flag") != "1": bad.append("switch flag " + str(vals.get("flag")))
# A click half-way along a scrollbar of exponent mf = 2 gives (1/2)^2, not 1/2.
if not 0.15 < float(vals.get("curve", 1)) < 0.35: bad.append("scrollbar mf = 2: " + str(vals.get("curve")))
if vals.get("switched") != "0": bad.append("g3x_GetSwitch " + str(vals.get("switched")))
# The pointer at (200, 150) from the top-left of the 400x300 area is (200, 150) from the
# bottom left; one left click in the drawing area (the others hit the controls' strip).
if vals.get("clics") != "1" or (vals.get("clicx"), vals.get("clicy")) != ("200", "150"):
    bad.append("g3x_GetClic %s at (%s, %s)" % (vals.get("clics"), vals.get("clicx"), vals.get("clicy")))
if int(vals.get("moves", 0)) < 1 or (vals.get("movex"), vals.get("movey")) != ("200", "150"):
    bad.append("mouse-move action %s, last (%s, %s)" % (vals.get("moves"), vals.get("movex"), vals.get("movey")))
if bad: print("FAIL: window input: " + "; ".join(bad)); sys.exit(1)
print("ok: drag, wheel, X/z, a key action, ctrl+w, a scrollbar, a switch, clicks, the mouse-move action and ESC behave as libg3x's")
PY
    # The ? panel: libg3x's translucent dark panel (alpha .5) over the now white background,
    # with white text at its top left.
    if [ -s help.png ]; then
      PYTHONPATH="$src/tests/cli" python3 - <<'PY' || fail=1
import subprocess, sys
from png import read_ppm, pixel
subprocess.run(["convert", "help.png", "-depth", "8", "help.ppm"], check=True)
img = read_ppm("help.ppm")
px = lambda x, y: pixel(img, x, y)  # from the top left
bad = []
if not all(110 <= c <= 150 for c in px(30, 285)): bad.append("panel over the background: %s" % (px(30, 285),))
if px(5, 5) != (255, 255, 255): bad.append("outside the panel: %s" % (px(5, 5),))
text = sum(1 for y in range(12, 60) for x in range(20, 200) if min(px(x, y)) > 230)
if text < 40: bad.append("%d white text pixels in the panel" % text)
if bad: print("FAIL: the ? panel: " + "; ".join(bad)); sys.exit(1)
print("ok: the ? panel")
PY
    else
      echo "FAIL: no screenshot of the ? panel"; fail=1
    fi
    ls interactive-*.00.png >/dev/null 2>&1 || { echo "FAIL: ctrl+p snapshot <name>-YYMMDD-HHMM.NN.png"; ls; fail=1; }
  fi
fi
[ $fail = 0 ] && echo "ok: libg3x programs build as C99, C11, C++ and run headless"
exit $fail
