#!/usr/bin/env bash
# The web page's readers of mesh and image files (web/src/obj_reader.cpp, src/io/image_read.cpp
# with stb_image) compiled to WebAssembly, as the page has them, make the same meshes and
# images bit for bit as compiled natively here (which obj_parity_test.cpp holds to the
# desktop's loadMesh): tests/web/asset_digest.cpp, built both ways, run under node and natively
# on tests/web/data, the example scenes' textures and assimp's test models. Exits 77 without
# emscripten, node or the web build's core library (make web).
# Usage: assets_wasm.sh SOURCE_DIR NATIVE_DIGEST_TOOL WEB_BUILD_DIR SCRATCH_DIR
set -euo pipefail
src=$(realpath "$1") native=$(realpath "$2") web=$3 out=$4
core=$web/illum/src/core/libillum_core.a
command -v em++ >/dev/null && command -v node >/dev/null ||
  { echo "SKIP: emscripten or node not installed (make deps installs them)"; exit 77; }
[ -f "$core" ] || { echo "SKIP: no web build ($core; make web builds it)"; exit 77; }
rm -rf "$out"; mkdir -p "$out/glm"; out=$(realpath "$out")
# GLM alone on the include path (the host's C headers in /usr/include must not be), stb last.
ln -s /usr/include/glm "$out/glm/glm"
export NODE_PATH=/usr/share/nodejs  # Debian's emscripten finds acorn there
{
  em++ -O2 -w -idirafter /usr/include/stb -c "$src/web/src/stb_image.cpp" -o "$out/stb_image.o" &&
    em++ -std=c++17 -O2 -fexceptions -Wall -Wextra -I"$src/include" -I"$src/src" \
      -I"$src/web/src" -I"$out/glm" -idirafter /usr/include/stb -sNODERAWFS=1 \
      -sALLOW_MEMORY_GROWTH=1 -sENVIRONMENT=node -o "$out/digest.js" \
      "$src/tests/web/asset_digest.cpp" "$src/web/src/obj_reader.cpp" \
      "$src/src/io/image_read.cpp" "$src/src/io/input_file.cpp" "$out/stb_image.o" "$core"
} >"$out/build.log" 2>&1 || { cat "$out/build.log"; exit 1; }
if grep -q 'warning:' "$out/build.log"; then cat "$out/build.log"; exit 1; fi
cd "$src"
files=(tests/web/data/*.obj tests/web/data/*.png scenes/textures/*.png)
models=/usr/share/assimp/models
if [ -d "$models" ]; then
  mapfile -t more < <(find "$models" -iname '*.obj' -o -iname '*.png' -o -iname '*.jpg' \
                        -o -iname '*.bmp' -o -iname '*.tga' | sort)
  files+=("${more[@]}")
fi
"$native" "${files[@]}" >"$out/native.txt"
node --no-experimental-fetch "$out/digest.js" "${files[@]}" >"$out/wasm.txt"
if ! diff "$out/native.txt" "$out/wasm.txt" >"$out/diff.txt"; then
  echo "FAIL: WebAssembly and native differ ($out/diff.txt):"; head -20 "$out/diff.txt"; exit 1
fi
echo "same in WebAssembly as natively: $(grep -c ': mesh of' "$out/native.txt") meshes," \
  "$(grep -c ': image of' "$out/native.txt") images, $(grep -vc ': mesh of\|: image of' \
  "$out/native.txt") messages, of ${#files[@]} files"
