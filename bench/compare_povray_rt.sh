#!/usr/bin/env bash
# Side-by-side timing of illum's Whitted ray tracer and POV-Ray 3.7 on the ray-tracing bench
# scenes: shadows and mirrors at depth 5 (docs/performance.md, "Ray tracing: shadows and
# mirrors against POV-Ray").
#
#   bench/compare_povray_rt.sh [BUILD_DIR]        (default: build)
#
# Builds nothing: BUILD_DIR must hold illum, scene_to_pov, image_diff and embree_raw (a
# Release build). Needs povray, hyperfine, python3.
# Environment: RUNS (default 5), WARMUP (default 1), WIDTH/HEIGHT (default 1920x1080),
# THREADS (default nproc), SCENES (default "rt_spheres rt_mesh1m"), OUT (default
# BUILD_DIR/bench-povray-rt), LOAD_MAX (default 0.7: wait until the 1-minute load average
# is below it before timing), LOAD_WAIT (default 900: give up waiting after that many
# seconds and time anyway, saying so).
#
# Like bench/compare_povray.sh: for each scene, scene_to_pov converts it (shadows, constant
# mirror reflection, max_trace_level = depth + 1, adc_bailout 0), then hyperfine times in the
# same run `illum render` and `povray` (all cores, one ray per pixel, no anti-aliasing, no
# display), each WARMUP + RUNS times, whole commands. A last POV-Ray run prints its own
# statistics (parse / trace time, rays, shadow ray tests). Then the two PNGs are compared
# pixel by pixel, and embree_raw replays illum's ray tree for the scene: it counts every ray
# illum traces (primary + shadow + mirror), times Embree alone on them, and times
# illum::render in-process. Before the scenes, two small untimed checks of the conversion:
# facing mirrors at depths 1 and 2 (POV-Ray's recursion depth = illum's), and a glass
# sphere with shadows (transparency, ior 1.5). Prints Markdown tables; raw data stay in OUT.
set -euo pipefail

here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
build=${1:-build}
[[ -d $build ]] || { echo "compare_povray_rt.sh: no build directory '$build'" >&2; exit 2; }
build=$(cd "$build" && pwd)
runs=${RUNS:-5}
warmup=${WARMUP:-1}
width=${WIDTH:-1920}
height=${HEIGHT:-1080}
threads=${THREADS:-$(nproc)}
scenes=${SCENES:-"rt_spheres rt_mesh1m"}
out=${OUT:-$build/bench-povray-rt}
load_max=${LOAD_MAX:-0.7}
load_wait=${LOAD_WAIT:-900}

for tool in "$build/illum" "$build/scene_to_pov" "$build/image_diff" "$build/embree_raw"; do
  [[ -x $tool ]] || { echo "compare_povray_rt.sh: missing $tool (build the project first)" >&2; exit 2; }
done
for cmd in povray hyperfine python3; do
  command -v "$cmd" >/dev/null || { echo "compare_povray_rt.sh: '$cmd' not found" >&2; exit 2; }
done

mkdir -p "$out"
cd "$out"  # POV-Ray's default I/O restrictions allow writing in the current directory

# shellcheck source=bench/common.sh
source "$here/common.sh"  # machine_lines, pov, time_scene

# --- Untimed checks of the conversion (320x240) -------------------------------------------
for d in 1 2; do
  cat >"check-depth$d.json" <<EOF
{"comment": "Two facing mirrors (kr 0.9): the picture changes with every level of recursion.",
 "camera": {"position": [0, -3, 0.5], "target": [0, 5, 0.3], "fovy": 50},
 "lights": [{"position": [0, 0, 4]}], "background": [0.2, 0.3, 0.5],
 "raytrace": {"shadows": true, "depth": $d},
 "objects": [
  {"shape": "plane", "size": 20, "transform": {"rotate": [90, 1, 0, 0], "translate": [0, 5, 0]},
   "material": {"color": [0.9, 0.9, 0.9], "ambi": 0, "diff": 0.05, "spec": 0, "reflection": 0.9}},
  {"shape": "plane", "size": 20, "transform": {"rotate": [-90, 1, 0, 0], "translate": [0, -5, 0]},
   "material": {"color": [0.9, 0.9, 0.9], "ambi": 0, "diff": 0.05, "spec": 0, "reflection": 0.9}},
  {"shape": "plane", "size": 20, "material": {"color": [0.3, 0.6, 0.3], "diff": 0.7, "spec": 0}},
  {"shape": "sphere", "center": [0.8, 1, 0.6], "radius": 0.6, "material": {"color": [0.9, 0.2, 0.1], "diff": 0.7}}
 ]}
EOF
done
cat >check-glass.json <<'EOF'
{"comment": "A glass sphere (kt 0.6, ior 1.5) with shadows in front of a red sphere.",
 "camera": {"position": [0, -6, 2], "target": [0, 0, 0.8], "fovy": 40},
 "lights": [{"position": [3, -4, 6]}], "background": [0.2, 0.3, 0.5],
 "raytrace": {"shadows": true, "depth": 5},
 "objects": [
  {"shape": "plane", "size": 20, "material": {"color": [0.3, 0.6, 0.3], "diff": 0.7, "spec": 0}},
  {"shape": "sphere", "center": [0.5, 3, 1], "radius": 1, "material": {"color": [0.9, 0.2, 0.1], "diff": 0.7}},
  {"shape": "sphere", "center": [0, 0, 1], "radius": 1,
   "material": {"color": [0.3, 0.3, 0.9], "ambi": 0.1, "diff": 0.3, "spec": 0.5, "shine": 0.9,
                "transparency": 0.6, "ior": 1.5}}
 ]}
EOF
checks="check-depth1 check-depth2 check-glass"
for c in $checks; do
  "$build/scene_to_pov" "$c.json" "$c.pov" --width 320 --height 240 >/dev/null 2>"$c.convert.err"
  pov "$c.pov" "$c-povray.png" 320 240 >"$c.povray.log" 2>&1
  "$build/illum" render "$c.json" -o "$c-illum.png" --width 320 --height 240 -q
  "$build/image_diff" "$c-illum.png" "$c-povray.png" --json >"$c.diff.json"
done
# The two depths must differ (otherwise the depth check proves nothing).
"$build/image_diff" check-depth1-illum.png check-depth2-illum.png --json >check-depth1-vs-2.diff.json

# --- Wait for a quiet machine --------------------------------------------------------------
waited=0
while python3 -c "import sys; sys.exit(float(open('/proc/loadavg').read().split()[0]) < $load_max)"; do
  if ((waited >= load_wait)); then
    echo "compare_povray_rt.sh: load still $(cut -d' ' -f1 /proc/loadavg) after ${waited} s; timing anyway" >&2
    break
  fi
  sleep 10
  waited=$((waited + 10))
done

{
  machine_lines
  echo "waited ${waited} s for load < $load_max"
  echo "load average before: $(cut -d' ' -f1-3 /proc/loadavg)"
  echo "image: ${width}x${height}, threads: $threads, runs: $warmup warmup + $runs"
} | tee machine.txt >&2

for scene in $scenes; do
  json="$here/scenes/$scene.json"
  time_scene "$scene" "$json"
  "$build/image_diff" "$scene-illum.png" "$scene-povray.png" --list 10 >"$scene.diff.txt"
  # illum's ray tree, Embree alone on it, illum::render in the same process.
  "$build/embree_raw" "$json" --width "$width" --height "$height" --runs "$runs" --json \
    >"$scene.raw.json"
done

echo "load average after: $(cut -d' ' -f1-3 /proc/loadavg)" | tee -a machine.txt >&2

# shellcheck disable=SC2086  # one argument per scene name
python3 - "$width" "$height" "$checks" $scenes <<'EOF'
import json, re, sys
width, height, checks = int(sys.argv[1]), int(sys.argv[2]), sys.argv[3].split()
scenes = sys.argv[4:]
def agree(d):
    return f"{100 * d['fraction']:.4f} % | {d['max']}/255"
print("Conversion checks at 320x240 (pixels within 2/255 | max diff):")
print()
print("| check | illum vs POV-Ray |")
print("|---|---|")
for c in checks:
    print(f"| {c} | {agree(json.load(open(f'{c}.diff.json')))} |")
print(f"| check-depth1 vs check-depth2 (illum, must differ) | "
      f"{agree(json.load(open('check-depth1-vs-2.diff.json')))} |")
print()
print("| scene | triangles | illum median wall (s) | POV-Ray median wall (s) | POV-Ray / illum "
      "| illum rays (M) | illum Mrays/s | POV-Ray rays (M) | POV-Ray Mrays/s "
      "| POV-Ray parse / trace (s) | pixels within 2/255 | max diff |")
print("|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|")
raws = {}
for scene in scenes:
    res = {r["command"]: r for r in json.load(open(f"{scene}.hyperfine.json"))["results"]}
    ti, tp = res["illum"]["median"], res["povray"]["median"]
    tri = int(re.search(r"(\d+) triangles", open(f"{scene}.convert.txt").read()).group(1))
    log = open(f"{scene}.povray.log", errors="replace").read()
    def pov_time(label):
        m = re.search(label + r" Time:.*?\(([\d.]+) seconds\)", log)
        return m.group(1) if m else "?"
    def pov_count(label):
        m = re.search(label + r":\s+(\d+)", log)
        return int(m.group(1)) if m else 0
    pov_rays = pov_count("Rays") + pov_count("Shadow Ray Tests")
    raw = raws[scene] = json.load(open(f"{scene}.raw.json"))
    n = raw["rays"]["total"]
    d = json.load(open(f"{scene}.diff.json"))
    print(f"| {scene} | {tri:,} | {ti:.3f} (min {res['illum']['min']:.3f}) "
          f"| {tp:.3f} (min {res['povray']['min']:.3f}) | {tp / ti:.2f} "
          f"| {n / 1e6:.2f} | {n / ti / 1e6:.2f} | {pov_rays / 1e6:.2f} | {pov_rays / tp / 1e6:.2f} "
          f"| {pov_time('Parse')} / {pov_time('Trace')} | {agree(d)} |")
print()
print("illum's rays by kind (embree_raw) and POV-Ray's own counts (its statistics):")
print()
print("| scene | primary | shadow (+ not traced: light below the horizon) | mirror | refracted | deepest bounce "
      "| POV-Ray rays (primary + reflected) | POV-Ray shadow ray tests | POV-Ray max level |")
print("|---|---:|---:|---:|---:|---:|---:|---:|---:|")
for scene in scenes:
    r = raws[scene]["rays"]
    log = open(f"{scene}.povray.log", errors="replace").read()
    rays = re.search(r"Rays:\s+(\d+)", log)
    sh = re.search(r"Shadow Ray Tests:\s+(\d+)", log)
    lvl = re.search(r"Max Level:\s+(\S+)", log)
    print(f"| {scene} | {r['primary']:,} | {r['shadow']:,} (+{r['shadow_below_horizon']:,}) "
          f"| {r['mirror']:,} | {r['refracted']:,} | {raws[scene]['max_depth']} "
          f"| {int(rays.group(1)) if rays else 0:,} | {int(sh.group(1)) if sh else 0:,} "
          f"| {lvl.group(1) if lvl else '?'} |")
print()
print("Embree alone on illum's rays against the whole illum::render, same process (embree_raw, "
      "medians):")
print()
print("| scene | raw: primary 1-ray / 8-wide, shadow, mirror (Mrays/s) | raw all (Mrays/s) "
      "| raw all, 8-wide primaries (Mrays/s) | BVH build (s) | illum::render (s) "
      "| illum Mrays/s | illum / raw | illum minus build Mrays/s | (minus build) / raw |")
print("|---|---|---:|---:|---:|---:|---:|---:|---:|---:|")
for scene in scenes:
    raw = raws[scene]
    r, s, m = raw["rays"], raw["seconds"], raw["mrays_per_s"]
    rate = lambda k, t: r[k] / s[t] / 1e6 if s[t] > 0 else 0.0
    print(f"| {scene} | {rate('primary', 'primary'):.2f} / {rate('primary', 'primary_packets8'):.2f}, "
          f"{rate('shadow', 'shadow'):.2f}, {rate('mirror', 'mirror'):.2f} "
          f"| {m['raw']:.2f} | {m['raw_packets8']:.2f} | {s['build']:.3f} | {s['render']:.3f} "
          f"| {m['illum_render']:.2f} | {100 * m['illum_render'] / m['raw']:.0f} % "
          f"| {m['illum_render_minus_build']:.2f} "
          f"| {100 * m['illum_render_minus_build'] / m['raw']:.0f} % |")
EOF
