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
echo "pictures in $out/"
