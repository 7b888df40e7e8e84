#!/usr/bin/env bash
# Side-by-side timing of illum and POV-Ray 3.7 on the bench scenes (docs/performance.md).
#
#   bench/compare_povray.sh [BUILD_DIR]        (default: build)
#
# Builds nothing: BUILD_DIR must hold illum, scene_to_pov and image_diff (a Release build
# with Google Benchmark found, which adds bench/). Needs povray, hyperfine, python3.
# Environment: RUNS (default 5), WARMUP (default 1), WIDTH/HEIGHT (default 1920x1080),
# THREADS (default nproc), SCENES (default "shine mesh1m"), OUT (default BUILD_DIR/bench-povray).
#
# For each scene: converts it to POV-Ray with scene_to_pov, then hyperfine times, in the
# same run, `illum render` and `povray` (all cores, one ray per pixel, no anti-aliasing, no
# display), each WARMUP + RUNS times. Both timings are the whole command: for the mesh
# scene illum's includes JSON parsing, mesh generation and the Embree BVH build, and
# POV-Ray's includes parsing the converted .pov (the mesh written out as mesh2) and its
# own bounding. A last POV-Ray run prints its own parse / trace split. Then the two PNGs
# are compared pixel by pixel. Prints a Markdown table; raw data stay in OUT.
set -euo pipefail

here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
build=${1:-build}
[[ -d $build ]] || { echo "compare_povray.sh: no build directory '$build'" >&2; exit 2; }
build=$(cd "$build" && pwd)
runs=${RUNS:-5}
warmup=${WARMUP:-1}
width=${WIDTH:-1920}
height=${HEIGHT:-1080}
threads=${THREADS:-$(nproc)}
scenes=${SCENES:-"shine mesh1m"}
out=${OUT:-$build/bench-povray}

for tool in "$build/illum" "$build/scene_to_pov" "$build/image_diff"; do
  [[ -x $tool ]] || { echo "compare_povray.sh: missing $tool (build the project first)" >&2; exit 2; }
done
for cmd in povray hyperfine python3; do
  command -v "$cmd" >/dev/null || { echo "compare_povray.sh: '$cmd' not found" >&2; exit 2; }
done

mkdir -p "$out"
cd "$out"  # POV-Ray's default I/O restrictions allow writing in the current directory

# shellcheck source=bench/common.sh
source "$here/common.sh"
{
  machine_lines
  echo "load average before: $(cut -d' ' -f1-3 /proc/loadavg)"
  echo "image: ${width}x${height}, threads: $threads, runs: $warmup warmup + $runs"
} | tee machine.txt >&2

for scene in $scenes; do
  time_scene "$scene" "$here/scenes/$scene.json"
done
# Fixed cost of each command: an empty scene rendered at 1x1 (start-up, scene set-up,
# shutdown). POV-Ray 3.7's front end polls its back end with 10-50 ms sleeps, which
# costs it a constant ~0.7 s per run whatever the scene.
echo '{"objects": []}' >empty.json
printf '#version 3.7;\nglobal_settings { assumed_gamma 1.0 }\ncamera { location <0,0,-5> look_at <0,0,0> }\n' >empty.pov
echo "== empty scene at 1x1 (fixed cost)" >&2
hyperfine --style basic --warmup "$warmup" --runs "$runs" --export-json empty.hyperfine.json \
  -n illum "'$build/illum' render empty.json -o empty-illum.png --width 1 --height 1 -q" \
  -n povray "povray +Iempty.pov +Oempty-povray.png +W1 +H1 -A +WT$threads -D +FN File_Gamma=1.0 -GA" >&2

echo "load average after: $(cut -d' ' -f1-3 /proc/loadavg)" | tee -a machine.txt >&2

# shellcheck disable=SC2086  # one argument per scene name
python3 - "$width" "$height" $scenes <<'EOF'
import json, re, sys
width, height = int(sys.argv[1]), int(sys.argv[2])
rays = width * height
print()
print("| scene | triangles | illum median wall (s) | POV-Ray median wall (s) | POV-Ray / illum "
      "| illum Mrays/s | POV-Ray Mrays/s | POV-Ray parse / trace (s) | pixels within 2/255 "
      "| max diff |")
print("|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|")
for scene in sys.argv[3:]:
    res = {r["command"]: r for r in json.load(open(f"{scene}.hyperfine.json"))["results"]}
    ti, tp = res["illum"]["median"], res["povray"]["median"]
    tri = re.search(r"(\d+) triangles", open(f"{scene}.convert.txt").read()).group(1)
    log = open(f"{scene}.povray.log", errors="replace").read()
    def pov_time(label):
        m = re.search(label + r" Time:.*?\(([\d.]+) seconds\)", log)
        return m.group(1) if m else "?"
    d = json.load(open(f"{scene}.diff.json"))
    print(f"| {scene} | {int(tri):,} | {ti:.3f} (min {res['illum']['min']:.3f}) "
          f"| {tp:.3f} (min {res['povray']['min']:.3f}) | {tp / ti:.2f} "
          f"| {rays / ti / 1e6:.2f} | {rays / tp / 1e6:.2f} "
          f"| {pov_time('Parse')} / {pov_time('Trace')} "
          f"| {100 * d['fraction']:.4f} % | {d['max']}/255 |")
res = {r["command"]: r for r in json.load(open("empty.hyperfine.json"))["results"]}
print()
print(f"Fixed cost (empty scene, 1x1): illum {res['illum']['median']:.3f} s, "
      f"POV-Ray {res['povray']['median']:.3f} s (medians).")
EOF
