#!/usr/bin/env bash
# Configures and builds illum's portable core alone (tests/portable/CMakeLists.txt: illum as a
# subdirectory, every optional layer off) with Embree, TBB, assimp, GLFW and pkg-config hidden
# from CMake, runs a program built on it, and checks that the core's sources include nothing
# but GLM and the standard library.
# Usage: build_core_alone.sh SOURCE_DIR SCRATCH_DIR
set -euo pipefail
src=$1 out=$2
rm -rf "$out"; mkdir -p "$out"
# 1. The includes: <glm/...> or a standard header (no extension, no folder); quoted ones of the
# core's own headers. parallel.cpp includes TBB under ILLUM_WITH_TBB only.
bad=$(grep -Hn '^#include' "$src"/src/core/*.cpp "$src"/src/core/*.h "$src"/include/illum/*.h \
        "$src"/include/illum/shading/*.h |
      grep -v -E '#include <(glm/[a-z0-9_/]+\.hpp|[a-z_]+)>|#include "(illum/[a-z_]+\.h|illum/shading/[a-z_.]+|core/[a-z_]+\.h|illumination\.glsl)"' |
      grep -v 'src/core/parallel.cpp:.*<tbb/parallel_for.h>' || true)
if [ -n "$bad" ]; then echo "the portable core includes more than GLM and the standard library:"; echo "$bad"; exit 1; fi
# Every quoted include of the core must be a core header (not io's, cpu's, gl's...).
for h in $(grep -ho '#include "illum/[a-z_/]*\.h"' "$src"/src/core/*.cpp "$src"/include/illum/*.h | sed 's/.*"\(.*\)"/\1/' | sort -u); do
  case $h in illum/shading/*) ;; illum/*/*) echo "the core includes $h (another layer)"; exit 1;; esac
done
# 2. Configure and build with the other libraries hidden.
cmake --no-warn-unused-cli -S "$src/tests/portable" -B "$out" -DILLUM_SOURCE_DIR="$src" -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_DISABLE_FIND_PACKAGE_embree=ON -DCMAKE_DISABLE_FIND_PACKAGE_TBB=ON \
  -DCMAKE_DISABLE_FIND_PACKAGE_assimp=ON -DCMAKE_DISABLE_FIND_PACKAGE_glfw3=ON \
  -DCMAKE_DISABLE_FIND_PACKAGE_PkgConfig=ON -DCMAKE_DISABLE_FIND_PACKAGE_ZLIB=ON >"$out/configure.log" ||
  { cat "$out/configure.log"; exit 1; }
cmake --build "$out" -j 2 >"$out/build.log" 2>&1 || { tail -40 "$out/build.log"; exit 1; }
if grep -q 'warning:' "$out/build.log"; then grep 'warning:' "$out/build.log"; exit 1; fi
# 3. Only the core was built, and the program runs.
targets=$(cd "$out" && cmake --build . --target help | grep -o 'illum_[a-z]*' | sort -u | tr '\n' ' ')
[ "$targets" = "illum_core " ] || { echo "targets built: $targets (expected illum_core only)"; exit 1; }
"$out/core_only" >"$out/run.log" 2>&1 || { cat "$out/run.log"; exit 1; }
cat "$out/run.log"
grep -q 'mesh.json:1:.*this program reads no mesh files' "$out/run.log"
if nm -C "$out/illum/src/core/libillum_core.a" | grep -q -E ' U (tbb|rtc|Assimp|glfw)'; then
  echo "the core refers to TBB, Embree, assimp or GLFW"; exit 1
fi
echo "portable core: built alone and ran"
