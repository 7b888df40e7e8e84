#!/usr/bin/env bash
# The Python module's overhead and import time (docs/performance.md, "The Python module"):
#   - the same picture made in C++ with the library and through Python (illum.figure,
#     illum.render: the array without a copy), alternately, picture by picture, in one process
#     (build/render_timer embeds the interpreter), at 1920x1080: the shine figure and
#     scenes/primitives.json, PAIRS pairs each (default 40). Reported: the medians of each side,
#     wall-clock and the process's CPU time (every thread's), and the median of the pairs'
#     ratios with its quartiles (a change of load on the machine hits both sides of a pair).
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
for job in "figure - 1920 1080" "render $src/scenes/primitives.json 1920 1080"; do
  set -- $job
  "$build/render_timer" "$@" "$pairs" >"$tmp/$1"
  "$python" - "$1" "$tmp/$1" <<'PY'
import statistics, sys
name, rows = sys.argv[1], [tuple(map(float, line.split())) for line in open(sys.argv[2])]
what = "shine figure" if name == "figure" else "primitives.json"
for k, kind in ((0, "wall"), (1, "CPU ")):
    c = statistics.median(r[k] for r in rows)
    p = statistics.median(r[k + 2] for r in rows)
    ratios = sorted(r[k + 2] / r[k] - 1 for r in rows)
    q1, med, q3 = statistics.quantiles(ratios, n=4)
    print("%-16s 1920x1080 %s  C++ %7.1f ms  Python %7.1f ms  pairs: Python %+6.2f %% "
          "(quartiles %+.2f, %+.2f %%; %d pairs)" % (what, kind, 1e3 * c, 1e3 * p, 100 * med,
                                                     100 * q1, 100 * q3, len(rows)))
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
