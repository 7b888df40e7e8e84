#!/usr/bin/env bash
# Prepares build-gpu/ for issue 3's NVIDIA measurement on a lent device machine (see
# docs/performance.md, "On an NVIDIA GPU"): gl_bench built here, the shared libraries it needs
# that the device image may lack (compressed), and glvnd's EGL/GL loaders from Debian (the
# device has NVIDIA's driver but maybe no loader). Run here, once:
#
#   bash bench/gpu/prepare.sh [BUILD_DIR]        (default build-glbench; about 30 MB result)
#
# then, on the device (one prepared call; build-gpu is ignored by git, so carry it):
#   run(command="bash bench/gpu/run.sh", carry=["build-gpu"], timeout_s=420)
set -euo pipefail
build=${1:-build-glbench}
out=build-gpu
cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$build" -j"$(nproc)" --target gl_bench
rm -rf "$out"
mkdir -p "$out/gl" "$out/lib/fallback"
cp "$build/gl_bench" "$out/"
# Every library gl_bench loads but glibc's own; libstdc++ and libgcc_s go to fallback/, used
# only where the device has none (a newer system copy is backward compatible, ours is not
# forward compatible with a driver that needs a newer one).
ldd "$build/gl_bench" | awk '$3 ~ /^\// { print $3 }' | while read -r lib; do
  case $(basename "$lib") in
    libc.so* | libm.so* | libdl.so* | libpthread.so* | librt.so* | ld-linux*) ;;
    libstdc++.so* | libgcc_s.so*) cp -L "$lib" "$out/lib/fallback/" ;;
    *) cp -L "$lib" "$out/lib/" ;;
  esac
done
tar -C "$out" -cJf "$out/lib.tar.xz" lib
rm -rf "$out/lib"
(cd "$out/gl" && apt-get download libegl1 libglvnd0 libopengl0 libgl1 libglx0 libgles2 2>/dev/null)
ls "$out/gl"/*.deb >/dev/null
echo "prepare.sh: $(du -sh "$out" | cut -f1) in $out/ ($(ls "$out/gl" | wc -l) loader packages)"
