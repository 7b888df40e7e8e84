#!/usr/bin/env bash
# Runs gl_bench on the device machine's NVIDIA GPU through the EGL device platform (issue 3's
# "measure the same there"), from what bench/gpu/prepare.sh put in build-gpu/. Writes
# $OUT/gl_bench_gpu.txt (the same tables as on llvmpipe) and prints it.
#
#   LOCAL=1 bash bench/gpu/run.sh   checks the script here: no packages unpacked, Mesa's
#                                   surfaceless platform, one short round per scene
set -uo pipefail
g=build-gpu
[[ -x $g/gl_bench && -f $g/lib.tar.xz ]] || { echo "run.sh: run bench/gpu/prepare.sh first (and carry build-gpu)" >&2; exit 2; }
out=${OUT:-$g}
mkdir -p "$out"
lib=/tmp/illum-gpu-lib
rm -rf "$lib" && mkdir -p "$lib" && tar -C "$lib" -xJf "$g/lib.tar.xz"
export LD_LIBRARY_PATH=$lib/lib${LD_LIBRARY_PATH:+:$LD_LIBRARY_PATH}
if [[ -n ${LOCAL:-} ]]; then
  export ILLUM_EGL_PLATFORM=surfaceless
  args=(--budget 1 --max-frames 3 --min-frames 1)
else
  for f in "$g"/gl/*.deb; do dpkg -x "$f" /; done
  ldconfig
  vendor=/usr/local/nvidia/share/glvnd/egl_vendor.d/10_nvidia.json
  [[ -f $vendor ]] && export __EGL_VENDOR_LIBRARY_FILENAMES=$vendor
  export ILLUM_EGL_PLATFORM=device
  args=(--max-frames 200)
fi
ldconfig -p | grep -q 'libstdc++\.so\.6 ' || export LD_LIBRARY_PATH=$LD_LIBRARY_PATH:$lib/lib/fallback
{
  echo "date: $(date -u '+%Y-%m-%d %H:%M:%S UTC')"
  echo "machine: $(nproc) CPUs, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2- | sed 's/^ *//')"
  command -v nvidia-smi >/dev/null && nvidia-smi --query-gpu=name,driver_version,memory.total --format=csv,noheader
  echo "command: ILLUM_EGL_PLATFORM=$ILLUM_EGL_PLATFORM gl_bench ${args[*]}"
  echo
  "$g/gl_bench" "${args[@]}"
  echo "gl_bench exit status: $?"
} >"$out/gl_bench_gpu.txt" 2>&1
cat "$out/gl_bench_gpu.txt"
