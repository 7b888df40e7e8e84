#!/usr/bin/env bash
# The libg3x layer against an independent reference built on the real freeglut: the same scene
# (tests/g3x/reference/ff_scene.h: GLUT sphere, torus, cube and cone, a lit quad, an unlit line,
# g3x_Material, glTranslate/glRotate/glScale) drawn (1) by a libg3x program on illum's
# libg3x.so, headless, and (2) by a plain freeglut program that sets libg3x 6d's GL state and
# per-frame calls itself (tests/g3x/reference/freeglut_ref.c), under Xvfb. Both run on Mesa's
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
cc -std=c99 -Wall -Wextra -Werror "$src/tests/g3x/programs/ffscene.c" $flags -o ffscene || { echo "FAIL: ffscene.c"; exit 1; }
# The reference must not see illum's headers: freeglut's own, -lglut.
cc -std=c99 -Wall -Wextra -Werror "$src/tests/g3x/reference/freeglut_ref.c" -lglut -lGLU -lGL -lm -o reference \
  || { echo "FAIL: freeglut_ref.c"; exit 1; }
G3X_SNAPSHOT=ours.png ./ffscene 2>ours.err || { echo "FAIL: the libg3x program"; cat ours.err; exit 1; }

for n in $(seq 171 210); do [ -e /tmp/.X11-unix/X$n ] || [ -e /tmp/.X$n-lock ] || { disp=$n; break; }; done
Xvfb :$disp -screen 0 1024x768x24 -nolisten tcp >/dev/null 2>&1 &
xvfb=$!
trap 'kill $xvfb 2>/dev/null' EXIT
for i in $(seq 50); do [ -e /tmp/.X11-unix/X$disp ] && break; sleep 0.1; done
DISPLAY=:$disp LIBGL_ALWAYS_SOFTWARE=1 timeout 60 ./reference ref.ppm 2>ref.err || { echo "FAIL: the freeglut reference"; cat ref.err; exit 1; }

PYTHONPATH="$src/tests/cli" python3 - <<'PY'
import sys
from png import read
w, h, ours = read("ours.png")[:3]
data = open("ref.ppm", "rb").read()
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
print("libg3x on illum vs freeglut reference: %.4f of pixels equal, %.4f within 3/255, largest difference %d"
      % (exact / n, near / n, worst))
if near / n < 0.99: print("FAIL: below 99 % within 3/255"); sys.exit(1)
PY
