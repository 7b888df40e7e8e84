#!/usr/bin/env bash
# Regenerates the pictures of docs/ with illum itself. Usage: docs/make-figures.sh [BUILD_DIR]
set -euo pipefail
cd "$(dirname "$0")/.."
illum=${1:-build}/illum
out=docs/images
mkdir -p "$out"
"$illum" figure shine -o "$out/shine.png" -q
"$illum" figure falloff -o "$out/falloff.png" -q
"$illum" decompose scenes/decompose.json -o "$out/decompose.png" -q
"$illum" render scenes/primitives.json -o "$out/primitives.png" -q
for m in course opengl phong blinn-phong; do
  "$illum" render scenes/decompose.json --model "$m" --width 320 --height 240 -o "$out/model-$m.png" -q
done
# A libg3x program (examples/14) as libg3x shows it, and with the course model.
g3x=$(dirname "$illum")/examples/example_14_libg3x_program
G3X_SNAPSHOT="$out/g3x-opengl.png" "$g3x" 2>/dev/null
G3X_MODEL=course G3X_SNAPSHOT="$out/g3x-course.png" "$g3x" 2>/dev/null
echo "pictures in $out/"
