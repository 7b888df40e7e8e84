#!/usr/bin/env bash
# The Python module's overhead and import time (docs/performance.md, "The Python module"):
#   - the same picture made in C++ with the library and through Python (illum.figure,
#     illum.render: the array without a copy), alternately, picture by picture, in one process
#     (build/render_timer embeds the interpreter), at 1920x1080: the shine figure and
#     scenes/primitives.json, PAIRS pairs each (default 40), and a 1x1 picture (what a call
#     costs beyond its picture), 25 x PAIRS pairs. Reported, wall-clock and the process's CPU
#     time (every thread's): the medians of each side, the median of the pairs' differences
#     and ratios with the ratios' quartiles (a change of load on the machine hits both sides of
#     a pair), and the minima of each side (the least disturbed picture).
#   - the module's import time: python3 -X importtime (illum and what it imports, numpy among
#     them; median of 9 runs), and hyperfine of `python3 -c "import illum"` against
#     `python3 -c "import numpy"` and `python3 -c pass`.
# Usage: bench/python/run.sh [BUILD_DIR]    (default build; needs build/python and
#                                             build/render_timer)
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
src=$(cd "$here/../.." && pwd)
build=$(realpath "${1:-$src/build}")
python=${PYTHON:-/usr/bin/python3}
pairs=${PAIRS:-40}
export PYTHONPATH="$build/python"
[ -x "$build/render_timer" ] || { echo "no $build/render_timer (cmake --build $build --target render_timer)"; exit 1; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
echo "machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //'); load average $(cut -d' ' -f1-3 /proc/loadavg)"
# name, render_timer's arguments, pairs: the goal's two pictures, and what one call costs
# beyond the picture (a 1x1 render of a sphere: the call, the hand-over to a render thread,
# the array).
for job in "shine-figure figure - 1920 1080 $pairs" \
           "primitives.json render $src/scenes/primitives.json 1920 1080 $pairs" \
           "1x1-sphere render $src/scenes/sphere.json 1 1 $((pairs * 25))"; do
  set -- $job
  name=$1; shift
  "$build/render_timer" "$@" >"$tmp/$name"
  "$python" - "$name" "$3x$4" "$tmp/$name" <<'PY'
import statistics, sys
name, size, rows = sys.argv[1], sys.argv[2], [tuple(map(float, l.split())) for l in open(sys.argv[3])]
for k, kind in ((0, "wall"), (1, "CPU ")):
    c = statistics.median(r[k] for r in rows)
    p = statistics.median(r[k + 2] for r in rows)
    q1, med, q3 = statistics.quantiles([r[k + 2] / r[k] - 1 for r in rows], n=4)
    d = statistics.median(r[k + 2] - r[k] for r in rows)
    lo_c, lo_p = min(r[k] for r in rows), min(r[k + 2] for r in rows)
    print("%-15s %9s %s  medians C++ %8.3f ms, Python %8.3f ms; pairs %+7.3f ms, %+6.2f %% "
          "(quartiles %+.2f, %+.2f %%); minima %8.3f, %8.3f ms (%+.2f %%); %d pairs"
          % (name, size, kind, 1e3 * c, 1e3 * p, 1e3 * d, 100 * med, 100 * q1, 100 * q3,
             1e3 * lo_c, 1e3 * lo_p, 100 * (lo_p / lo_c - 1), len(rows)))
PY
done
echo "import time (python3 -X importtime, cumulative, median of 9 runs):"
for i in 1 2 3 4 5 6 7 8 9; do "$python" -X importtime -c "import illum" 2>&1 | \
  awk -F'|' '/ illum$/ {gsub(/ /,"",$2); i=$2} / numpy$/ {gsub(/ /,"",$2); n=$2}
             / illum._illum$/ {gsub(/ /,"",$2); m=$2} END {print i, n, m}'; done | \
  sort -n | sed -n 5p | \
  awk '{printf "  import illum %.1f ms: numpy %.1f ms, the compiled module %.1f ms\n", $1/1000, $2/1000, $3/1000}'
if command -v hyperfine >/dev/null; then
  hyperfine -N --warmup 3 --runs 30 --export-markdown "$tmp/import.md" "$python -c pass" \
    "$python -c 'import numpy'" "$python -c 'import illum'" >/dev/null 2>&1 && cat "$tmp/import.md"
fi
