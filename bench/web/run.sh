#!/usr/bin/env bash
# The web page's performance, one command (docs/performance.md, "The web page"): illum's page
# and a three.js page drawing the same scenes in headless chromium (WebGL2 on SwiftShader
# without a GPU), against the native OpenGL renderer on this machine's OpenGL (llvmpipe
# without a GPU), the time to the first frame and the site's size. Prints Markdown tables;
# writes OUT/frame_times.json, OUT/frame_times.md and the side-by-side pictures.
#
#   bash bench/web/run.sh [BUILD_DIR] [frame_times.mjs options...]     (default: build)
#
# Needs: the site (make web: build-web/site, or SITE=DIR), web/node_modules (npm ci --prefix web;
# run here when it is missing), chromium, and BUILD_DIR/illum and BUILD_DIR/gl_frames (built here
# with `cmake --build BUILD_DIR --target gl_frames` when missing; ILLUM=path names another
# illum). Waits first for a quiet CPU
# (1-minute load average below QUIET_LOAD, default 0.7, or QUIET_WAIT seconds, default 120):
# others compile on this 2-core machine. SCENES=a,b and SIZES=800x600,320x240 choose what is
# measured; IMAGES=docs/images writes the pictures for the docs (default OUT/images);
# OUT defaults to build-web/bench.
set -euo pipefail
cd "$(dirname "$0")/../.."
build=${1:-build}
[[ $# -gt 0 ]] && shift
site=${SITE:-build-web/site}
out=${OUT:-build-web/bench}
[[ -f $site/index.html ]] || { echo "run.sh: no site in $site (make web)" >&2; exit 2; }
illum=${ILLUM:-$build/illum}
[[ -x $illum ]] || { echo "run.sh: no $illum (make build, or ILLUM=path)" >&2; exit 2; }
[[ -x $build/gl_frames ]] || cmake --build "$build" --target gl_frames
[[ -d web/node_modules/playwright-core && -d web/node_modules/three ]] || npm ci --prefix web

quiet=${QUIET_LOAD:-0.7}
wait_max=${QUIET_WAIT:-120}
load1() { cut -d' ' -f1 /proc/loadavg; }
waited=0
while awk -v l="$(load1)" -v q="$quiet" 'BEGIN { exit !(l >= q) }' && ((waited < wait_max)); do
  sleep 5
  waited=$((waited + 5))
done
note="quiet"
awk -v l="$(load1)" -v q="$quiet" 'BEGIN { exit !(l >= q) }' && note="NOT quiet: gave up waiting"

opts=(--site "$site" --build "$build" --illum "$illum" --out "$out")
[[ -n ${SCENES:-} ]] && opts+=(--scenes "$SCENES")
[[ -n ${SIZES:-} ]] && opts+=(--sizes "$SIZES")
[[ -n ${IMAGES:-} ]] && opts+=(--images "$IMAGES")
mkdir -p "$out"
{
  echo "command: bash bench/web/run.sh $build $*"
  echo "waited ${waited} s for a 1-minute load average below ${quiet}: ${note}"
  node bench/web/frame_times.mjs "${opts[@]}" "$@"
} | tee "$out/frame_times.md"
