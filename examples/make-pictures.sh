#!/usr/bin/env bash
# Runs every example headless and writes its picture beside it: examples/NN_topic.png.
# Usage: examples/make-pictures.sh [BUILD_DIR]
set -euo pipefail
build=$(realpath "${1:-$(dirname "$0")/../build}")
cd "$(dirname "$0")"
for exe in "$build"/examples/example_*; do
  name=$(basename "$exe"); name=${name#example_}
  ILLUM_SNAPSHOT="$name.png" ILLUM_FRAMES=1 G3X_SNAPSHOT="$name.png" "$exe"
  [ -f "$name.png" ] || { echo "$name wrote no picture" >&2; exit 1; }
done
echo "pictures in examples/"
