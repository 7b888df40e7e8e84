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
flags=$(PKG_CONFIG_PATH="$build" pkg-config --cflags --libs g3x) || { echo "FAIL: pkg-config g3x"; exit 1; }
progs="$src/tests/g3x/programs"
for std in c99 c11; do
  cc -std=$std -Wall -Wextra -Werror "$progs/sphere.c" $flags -o sphere_$std || { echo "FAIL: sphere.c as $std"; fail=1; }
  cc -std=$std -Wall -Wextra -Werror "$progs/scene6e.c" $flags -o scene6e_$std || { echo "FAIL: scene6e.c as $std"; fail=1; }
done
c++ -std=c++17 -Wall -Wextra -Werror "$progs/sphere_cpp.cpp" $flags -o sphere_cpp || { echo "FAIL: sphere_cpp.cpp as C++"; fail=1; }
cc -std=c99 "$progs/misuse.c" $flags -o misuse || { echo "FAIL: misuse.c"; fail=1; }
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
from png import read
def within(a, b, tol=3):
    A, B = read(a), read(b)
    if A[:2] != B[:2]: return 0.0, "sizes %s %s" % (A[:2], B[:2])
    n = A[0] * A[1]
    ok = sum(1 for y in range(A[1]) for x in range(A[0])
             if max(abs(A[2][y][3*x+k] - B[2][y][3*x+k]) for k in range(3)) <= tol)
    return ok / n, ""
bad = []
f, why = within("ff.png", "ref_ff.png")
if f < 0.99: bad.append("fixed-function vs illum opengl per vertex: %.4f %s" % (f, why))
c, why = within("course.png", "ref_course.png")
if c < 0.99: bad.append("G3X_MODEL=course vs illum course: %.4f %s" % (c, why))
d, _ = within("ff.png", "course.png", 0)
if d > 0.99: bad.append("G3X_MODEL=course changed nothing")
if bad: print("FAIL: " + "; ".join(bad)); sys.exit(1)
print("ok: fixed function %.4f, course model %.4f of pixels within 3/255 of illum's renders" % (f, c))
PY

# Misuse: messages, no crash, the program still runs.
G3X_SNAPSHOT=m.png ./misuse 2>err.txt; rc=$?
[ $rc = 0 ] && [ -s m.png ] || { echo "FAIL: misuse program exit $rc"; fail=1; }
for msg in "g3x_SetAnimFunction: NULL function" "key 'x' is reserved" "key 'k' is already used" \
           "NULL variable for \"bad\"" "g3x_SetDrawFunction: called after g3x_MainStart"; do
  grep -qF "$msg" err.txt || { echo "FAIL: no message \"$msg\""; cat err.txt; fail=1; }
done
G3X_SNAPSHOT=x.png G3X_FRAMES=zero ./sphere_c99 2>err.txt && { echo "FAIL: bad G3X_FRAMES accepted"; fail=1; }
grep -q G3X_FRAMES err.txt || { echo "FAIL: G3X_FRAMES message"; fail=1; }
env -u DISPLAY -u WAYLAND_DISPLAY ./sphere_c99 2>err.txt && { echo "FAIL: ran without a display"; fail=1; }
grep -q "G3X_SNAPSHOT" err.txt || { echo "FAIL: the no-display message should suggest G3X_SNAPSHOT"; cat err.txt; fail=1; }
[ $fail = 0 ] && echo "ok: libg3x programs build as C99, C11, C++ and run headless"
exit $fail
