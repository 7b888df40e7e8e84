#!/usr/bin/env bash
# The Python module's overhead and import time (docs/performance.md, "The Python module"):
#   - the same picture through Python (illum.figure / illum.render, the array without a copy)
#     and in C++ in-process (render_timer: the library's figure or renderer, then to8bit), at
#     1920x1080: the shine figure and scenes/primitives.json. ROUNDS rounds (default 5), each
#     one process of REPEATS pictures (default 10) of each side, alternated; medians of all,
#     of the wall-clock time and of the process's CPU time (every thread's: what the load of
#     other processes on the machine changes least).
#   - the module's import time: python3 -X importtime (illum's own modules against numpy's),
#     and hyperfine of `python3 -c "import illum"` against `python3 -c "import numpy"`.
# Usage: bench/python/run.sh [BUILD_DIR]    (default build; needs build/python and
#                                             build/render_timer)
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
src=$(cd "$here/../.." && pwd)
build=$(realpath "${1:-$src/build}")
python=${PYTHON:-/usr/bin/python3}
rounds=${ROUNDS:-5} repeats=${REPEATS:-10}
export PYTHONPATH="$build/python"
[ -x "$build/render_timer" ] || { echo "no $build/render_timer (cmake --build $build --target render_timer)"; exit 1; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
echo "machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //')"
for job in "figure - 1920 1080" "render $src/scenes/primitives.json 1920 1080"; do
  set -- $job
  for r in $(seq "$rounds"); do
    "$build/render_timer" "$@" "$repeats" >>"$tmp/cpp-$1"
    "$python" "$here/render_timer.py" "$@" "$repeats" >>"$tmp/py-$1"
  done
  "$python" - "$1" "$tmp/cpp-$1" "$tmp/py-$1" <<'PY'
import statistics, sys
name = sys.argv[1]
cpp, py = [[tuple(map(float, line.split())) for line in open(f)] for f in sys.argv[2:4]]
what = "shine figure" if name == "figure" else "primitives.json"
for k, kind in ((0, "wall"), (1, "CPU ")):
    c = statistics.median(t[k] for t in cpp)
    p = statistics.median(t[k] for t in py)
    print("%-16s 1920x1080 %s  C++ %7.1f ms  Python %7.1f ms  overhead %+6.2f %%  (medians of %d "
          "pictures each; min %.1f / %.1f ms)" % (what, kind, 1e3 * c, 1e3 * p, 100 * (p - c) / c,
                                                  len(cpp), 1e3 * min(t[k] for t in cpp),
                                                  1e3 * min(t[k] for t in py)))
PY
done
echo "import time (python3 -X importtime, cumulative microseconds, median of 5 runs):"
for i in 1 2 3 4 5; do "$python" -X importtime -c "import illum" 2>&1 | \
  awk -F'|' '/ illum$/ {gsub(/ /,"",$2); i=$2} / numpy$/ {gsub(/ /,"",$2); n=$2} END {print i, n}'; done | \
  sort -n | sed -n 3p | awk '{printf "  import illum %.1f ms, of which numpy %.1f ms\n", $1/1000, $2/1000}'
if command -v hyperfine >/dev/null; then
  hyperfine -N --warmup 3 --runs 20 --export-markdown "$tmp/import.md" \
    "$python -c 'import numpy'" "$python -c 'import illum'" >/dev/null 2>&1 && cat "$tmp/import.md"
fi
