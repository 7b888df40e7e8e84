#!/usr/bin/env bash
# Frame times of the OpenGL renderer on this machine's OpenGL (llvmpipe without a GPU)
# against a minimal GL program and libg3x-style immediate mode (docs/performance.md,
# "OpenGL renderer: frame times on llvmpipe").
#
#   bench/compare_gl.sh [BUILD_DIR] [gl_bench options...]     (default: build-glbench)
#
# Builds nothing: BUILD_DIR must hold gl_bench (cmake --build BUILD_DIR --target gl_bench).
# Waits first for a quiet CPU (1-minute load average below QUIET_LOAD, default 0.7, or
# QUIET_WAIT seconds, default 60, have passed: other engineers compile on this machine),
# then runs gl_bench once and prints its Markdown table with the load averages before and
# after. gl_bench options (see gl_bench --help): --budget SECONDS per case (default 10),
# --max-frames N (default 30), --scenes shine,mesh100k,mesh1m, --width/--height.
set -euo pipefail

build=${1:-build-glbench}
[[ $# -gt 0 ]] && shift
[[ -x $build/gl_bench ]] || { echo "compare_gl.sh: no $build/gl_bench (build the gl_bench target)" >&2; exit 2; }
quiet=${QUIET_LOAD:-0.7}
wait_max=${QUIET_WAIT:-60}

load1() { cut -d' ' -f1 /proc/loadavg; }
waited=0
while awk -v l="$(load1)" -v q="$quiet" 'BEGIN { exit !(l >= q) }' && ((waited < wait_max)); do
  sleep 5
  waited=$((waited + 5))
done
quiet_note="quiet"
awk -v l="$(load1)" -v q="$quiet" 'BEGIN { exit !(l >= q) }' && quiet_note="NOT quiet: gave up waiting"

echo "date: $(date -u '+%Y-%m-%d %H:%M:%S UTC')"
echo "machine: $(nproc) CPUs, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2- | sed 's/^ *//')"
echo "load average before: $(cut -d' ' -f1-3 /proc/loadavg) (waited ${waited} s for 1-min load < ${quiet}: ${quiet_note})"
echo "command: $build/gl_bench $*"
echo
status=0
"$build/gl_bench" "$@" || status=$?
echo
echo "load average after: $(cut -d' ' -f1-3 /proc/loadavg)"
exit $status
