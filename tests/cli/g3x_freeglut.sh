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
source "$src/tests/cli/common.bash"
flags=$(g3x_flags "$build") || { echo "FAIL: pkg-config g3x"; exit 1; }
for scene in ffscene ffscene2; do
  header=ff_scene.h; [ $scene = ffscene2 ] && header=ff_scene2.h
  cc -std=c99 -Wall -Wextra -Werror "$src/tests/g3x/programs/$scene.c" $flags -o $scene || { echo "FAIL: $scene.c"; exit 1; }
  # The reference must not see illum's headers: freeglut's own, -lglut.
  cc -std=c99 -Wall -Wextra -Werror -DFF_SCENE_H="\"$header\"" "$src/tests/g3x/reference/freeglut_ref.c" \
    -lglut -lGLU -lGL -lm -o reference_$scene || { echo "FAIL: freeglut_ref.c with $header"; exit 1; }
  G3X_SNAPSHOT=ours_$scene.png ./$scene 2>ours.err || { echo "FAIL: the libg3x program $scene"; cat ours.err; exit 1; }
done

start_xvfb 171 210 1024x768x24
fail=0
for scene in ffscene ffscene2; do
DISPLAY=:$disp LIBGL_ALWAYS_SOFTWARE=1 timeout 60 ./reference_$scene ref_$scene.ppm 2>ref.err \
  || { echo "FAIL: the freeglut reference of $scene"; cat ref.err; exit 1; }
PYTHONPATH="$src/tests/cli" python3 - $scene <<'PY' || fail=1
import sys
from png import read, read_ppm, compare
scene = sys.argv[1]
ours, ref = read("ours_%s.png" % scene), read_ppm("ref_%s.ppm" % scene)
w, h = ours[:2]
if ref[:2] != (w, h): print("FAIL: sizes %dx%d and %dx%d" % (w, h, ref[0], ref[1])); sys.exit(1)
n = w * h
equal, near, worst = compare(ours, ref)
lit = sum(1 for row in ref[2] for x in range(0, 3 * w, 3) if max(row[x:x + 3]) > 0)
if lit < 0.3 * n: print("FAIL: the reference drew too little (%d pixels)" % lit); sys.exit(1)
print("%s: libg3x on illum vs freeglut reference: %.4f of pixels equal, %.4f within 3/255, largest difference %d"
      % (scene, equal, near, worst))
if near < 0.99: print("FAIL: %s below 99 %% within 3/255" % scene); sys.exit(1)
PY
done
exit $fail
