#!/usr/bin/env bash
# Builds illum's portable core for WebAssembly with Debian's emscripten (the same project as
# build_core_alone.sh: tests/portable/CMakeLists.txt) and runs the program on it under node.
# Exits 77 (a skip) when emscripten or node is not installed.
# Usage: build_core_wasm.sh SOURCE_DIR SCRATCH_DIR
set -euo pipefail
src=$1 out=$2
command -v emcmake >/dev/null && command -v node >/dev/null ||
  { echo "SKIP: emscripten or node not installed (make deps installs them)"; exit 77; }
rm -rf "$out"; mkdir -p "$out"
# Debian's emscripten 3.1.6 finds its JavaScript modules (acorn) through NODE_PATH, and its
# output must run without node's experimental fetch (node 20's fetch cannot load its .wasm).
export NODE_PATH=/usr/share/nodejs
emcmake cmake --no-warn-unused-cli -S "$src/tests/portable" -B "$out" -DILLUM_SOURCE_DIR="$src" \
  -DCMAKE_BUILD_TYPE=Release >"$out/configure.log" 2>&1 || { cat "$out/configure.log"; exit 1; }
cmake --build "$out" -j 2 >"$out/build.log" 2>&1 || { tail -40 "$out/build.log"; exit 1; }
if grep -q 'warning:' "$out/build.log"; then grep -A3 'warning:' "$out/build.log"; exit 1; fi
node --no-experimental-fetch "$out/core_only.js" >"$out/run.log" 2>&1 || { cat "$out/run.log"; exit 1; }
cat "$out/run.log"
grep -q 'mesh.json:1:.*this program reads no mesh files' "$out/run.log"
grep -q 'core alone: ok' "$out/run.log"
echo "portable core: built for WebAssembly and ran under node"
