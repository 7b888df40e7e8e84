#!/usr/bin/env bash
# The libg3x layer against an independent reference built on the real freeglut: the same scene
# drawn (1) by a libg3x program on illum's libg3x.so, headless, and (2) by a plain freeglut
# program that sets libg3x's GL state and per-frame calls itself and computes its camera and
# light with libg3x's formulas (tests/g3x/reference/freeglut_ref.c), under Xvfb. Scenes:
# ff_scene.h (6d camera; GLUT sphere, torus, cube, cone, a lit quad, an unlit line) and
# ff_scene2.h (6e camera about a target, g3x_SetLightSpheric, coloured light, background,
# a glBegin/glNormal/glVertex sphere, non-uniform scaling, blending). Both run on Mesa's
# llvmpipe; the pictures must agree on 99 % of pixels within 3/255 (the issue's bar).
# Usage: g3x_freeglut.sh ILLUM SOURCE_DIR SCRATCH_DIR
set -u
illum=$1 src=$2 tmp=$3
build=$(dirname "$illum")
rm -rf "$tmp" && mkdir -p "$tmp" && cd "$tmp"
if ! command -v Xvfb >/dev/null || [ ! -e /usr/include/GL/freeglut.h ]; then
  echo "FAIL: needs Xvfb and freeglut's headers (make deps installs xvfb and libglut-dev)"; exit 1
fi
flags=$(PKG_CONFIG_PATH="$build" pkg-config --cflags --libs g3x) || { echo "FAIL: pkg-config g3x"; exit 1; }
if ldd "$build/libg3x.so" 2>/dev/null | grep -q libasan; then flags="$flags -fsanitize=address,undefined"; fi
for scene in ffscene ffscene2; do
  header=ff_scene.h; [ $scene = ffscene2 ] && header=ff_scene2.h
  cc -std=c99 -Wall -Wextra -Werror "$src/tests/g3x/programs/$scene.c" $flags -o $scene || { echo "FAIL: $scene.c"; exit 1; }
  # The reference must not see illum's headers: freeglut's own, -lglut.
  cc -std=c99 -Wall -Wextra -Werror -DFF_SCENE_H="\"$header\"" "$src/tests/g3x/reference/freeglut_ref.c" \
    -lglut -lGLU -lGL -lm -o reference_$scene || { echo "FAIL: freeglut_ref.c with $header"; exit 1; }
  G3X_SNAPSHOT=ours_$scene.png ./$scene 2>ours.err || { echo "FAIL: the libg3x program $scene"; cat ours.err; exit 1; }
done

for n in $(seq 171 210); do [ -e /tmp/.X11-unix/X$n ] || [ -e /tmp/.X$n-lock ] || { disp=$n; break; }; done
Xvfb :$disp -screen 0 1024x768x24 -nolisten tcp >/dev/null 2>&1 &
xvfb=$!
trap 'kill $xvfb 2>/dev/null' EXIT
# Until the server answers (up to 20 s: a loaded machine starts it slowly).
for i in $(seq 200); do xdpyinfo -display :$disp >/dev/null 2>&1 && break; sleep 0.1; done
fail=0
for scene in ffscene ffscene2; do
DISPLAY=:$disp LIBGL_ALWAYS_SOFTWARE=1 timeout 60 ./reference_$scene ref_$scene.ppm 2>ref.err \
  || { echo "FAIL: the freeglut reference of $scene"; cat ref.err; exit 1; }
PYTHONPATH="$src/tests/cli" python3 - $scene <<'PY' || fail=1
import sys
from png import read
scene = sys.argv[1]
w, h, ours = read("ours_%s.png" % scene)[:3]
data = open("ref_%s.ppm" % scene, "rb").read()
head, rest = data.split(b"\n", 1)
dims, rest = rest.split(b"\n", 1)
_, pix = rest.split(b"\n", 1)
rw, rh = map(int, dims.split())
if (rw, rh) != (w, h): print("FAIL: sizes %dx%d and %dx%d" % (w, h, rw, rh)); sys.exit(1)
n = w * h
exact = near = lit = 0
worst = 0
for y in range(h):
    row = ours[y]
    for x in range(w):
        i = 3 * (y * w + x)
        d = max(abs(row[3 * x + k] - pix[i + k]) for k in range(3))
        exact += d == 0
        near += d <= 3
        worst = max(worst, d)
        lit += max(pix[i:i + 3]) > 0
if lit < 0.3 * n: print("FAIL: the reference drew too little (%d pixels)" % lit); sys.exit(1)
print("%s: libg3x on illum vs freeglut reference: %.4f of pixels equal, %.4f within 3/255, largest difference %d"
      % (scene, exact / n, near / n, worst))
if near / n < 0.99: print("FAIL: %s below 99 %% within 3/255" % scene); sys.exit(1)
PY
done
exit $fail
