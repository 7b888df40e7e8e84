#!/usr/bin/env bash
# Renders a fixed set of pictures with every front end (CPU and GL renders of every scene, per
# vertex too, the figures, the decomposition, every example and the libg3x test programs
# headless) and prints one "sha256  name" line per picture. Two builds give the same list when
# their pictures are byte-identical: used to check that a refactoring changed no pixel.
# Usage: tests/tools/picture_hashes.sh BUILD_DIR OUT_DIR   (then: sha256sum -c, or diff two lists)
set -euo pipefail
build=$(realpath "$1"); out=$(mkdir -p "$2" && realpath "$2")
src=$(realpath "$(dirname "$0")/../..")
illum="$build/illum"
cd "$src"
for s in scenes/*.json; do
  n=$(basename "$s" .json)
  "$illum" render -q "$s" -o "$out/cpu_$n.png" --width 160 --height 120
  "$illum" render -q "$s" -o "$out/cpu4_$n.png" --width 96 --height 72 --spp 4
  "$illum" render -q "$s" -o "$out/gl_$n.png" --width 160 --height 120 --renderer gl
  "$illum" render -q "$s" -o "$out/glv_$n.png" --width 160 --height 120 --renderer gl --shading per-vertex
  for m in course opengl phong blinn-phong; do
    "$illum" render -q "$s" -o "$out/cpu_${n}_$m.png" --width 80 --height 60 --model $m --components diffuse,specular
  done
  "$illum" decompose -q "$s" -o "$out/dec_$n.png" --width 100 --height 75
done
"$illum" figure -q shine -o "$out/fig_shine.png" --width 400 --height 150
"$illum" figure -q falloff -o "$out/fig_falloff.png" --width 400 --height 150
(cd "$out" && for exe in "$build"/examples/example_*; do
  name=$(basename "$exe"); name=${name#example_}
  ILLUM_SNAPSHOT="ex_$name.png" ILLUM_FRAMES=1 G3X_SNAPSHOT="ex_$name.png" "$exe" >/dev/null 2>&1
done)
# The viewer's 3D view, in a window under Xvfb.
for s in sphere overlays; do
  xvfb-run -a "$illum" view "scenes/$s.json" --frames 3 --width 160 --height 120 \
    --screenshot "$out/view_$s.png" >/dev/null 2>&1
done
# libg3x programs of the tests, built against this build's libg3x.so, run headless.
for c in sphere teapot scene6e ffscene glut_shapes; do
  cc -std=c99 -o "$out/prog_$c" "$src/tests/g3x/programs/$c.c" -I"$src/include/g3x" -L"$build" -lg3x -lGL -lGLU -lm -Wl,-rpath,"$build" 2>/dev/null || continue
  (cd "$out" && G3X_SNAPSHOT="g3x_$c.png" G3X_FRAMES=2 "./prog_$c" >/dev/null 2>&1 || true)
  rm -f "$out/prog_$c"
done
cd "$out" && sha256sum -- *.png *.ppm 2>/dev/null | sort -k2
