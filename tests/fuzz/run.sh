#!/usr/bin/env bash
# Runs the libFuzzer harnesses of a fuzzing build (`make fuzz` calls it; tests/fuzz/README.md).
#
#   tests/fuzz/run.sh BUILD_DIR SECONDS HARNESS...
#
# Each harness first replays its regressions (tests/fuzz/regressions/<harness>/; one still
# failing counts as a finding), then runs SECONDS seconds (-max_total_time) on its working corpus
# BUILD_DIR/corpus/<harness>/ (new inputs go there) and the seeds tests/fuzz/corpus/<harness>/,
# with -timeout=10 (a hang is a finding), -rss_limit_mb=4096 and -print_final_stats=1. Crash,
# timeout, out-of-memory and leak inputs are written to BUILD_DIR/crashes/<harness>/, the log
# to BUILD_DIR/logs/<harness>.log, and a summary (executions per second, coverage cov:/ft:,
# corpus, findings) to BUILD_DIR/fuzz-summary.txt. libFuzzer stops a harness at its first
# finding; with FUZZ_KEEP_GOING=1 it is restarted for the rest of its time (up to 20 times),
# to find more than one. Exit status 1 when any harness found anything.
set -u
build=${1:?usage: run.sh BUILD_DIR SECONDS HARNESS...}
seconds=${2:?usage: run.sh BUILD_DIR SECONDS HARNESS...}
shift 2
here=$(cd "$(dirname "$0")" && pwd)
build=$(cd "$build" && pwd)
summary=${FUZZ_SUMMARY:-$build/fuzz-summary.txt}
mkdir -p "$build/logs" "$build/tmp"
export ILLUM_FUZZ_TMP=$build/tmp
# UBSan: stacks in reports (the build aborts on the first undefined behaviour). ASan: the
# illum core is in libg3x.so too (its symbols are local there); no ODR check across the two.
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_odr_violation=0:allocator_may_return_null=0}
# LeakSanitizer: the leaks of third-party libraries listed in lsan.supp are not findings.
export LSAN_OPTIONS=${LSAN_OPTIONS:-suppressions=$here/lsan.supp:print_suppressions=0}

{
  echo "illum fuzzing, $(date -u '+%Y-%m-%d %H:%M UTC'), $seconds s per harness, $(nproc) cores"
  echo "git $(git -C "$here" rev-parse --short HEAD 2>/dev/null)$(git -C "$here" diff --quiet 2>/dev/null || echo ' (modified tree)')"
  printf '%-15s %7s %10s %8s %6s %7s %7s %7s  %s\n' harness seconds execs exec/s cov ft corpus rss_mb findings
} > "$summary"

found_any=0
for h in "$@"; do
  exe=$build/$h
  if [ ! -x "$exe" ]; then
    echo "run.sh: $exe is missing (cmake --build $build --target fuzzers)" >&2
    printf '%-15s not built\n' "$h" >> "$summary"
    found_any=1
    continue
  fi
  corpus=$build/corpus/$h
  crashes=$build/crashes/$h
  log=$build/logs/$h.log
  mkdir -p "$corpus" "$crashes"
  stamp=$build/tmp/.stamp-$h
  opts=(-timeout=10 -rss_limit_mb=4096 -print_final_stats=1 -artifact_prefix="$crashes/")
  asan=$ASAN_OPTIONS
  case $h in
    fuzz_scene) opts+=(-dict="$here/scene.dict" -max_len=16384) ;;
    fuzz_scene_gl)  # Mesa keeps allocations for the life of the process: no leak checks
      opts+=(-dict="$here/scene.dict" -max_len=8192 -detect_leaks=0)
      asan=$asan:detect_leaks=0 ;;
    fuzz_scene_gen) opts+=(-max_len=1024) ;;
    fuzz_mesh) opts+=(-dict="$here/mesh.dict" -max_len=16384) ;;
    fuzz_image) opts+=(-max_len=16384 -close_fd_mask=2) ;;  # libg3x's messages on stderr
    fuzz_g3x) opts+=(-max_len=512 -close_fd_mask=2) ;;
  esac
  : > "$log"
  # First the regressions, under the sanitizers of this build (they also catch what the GCC
  # replay of `make test` cannot see, such as a float converted to an out-of-range integer).
  failing=""
  for f in "$here/regressions/$h"/*; do
    [ -f "$f" ] || continue
    case $(basename "$f") in .*|*.md) continue ;; esac
    echo "== regression $f" >> "$log"
    ASAN_OPTIONS=$asan timeout 120 "$exe" "${opts[@]}" -runs=1 "$f" >> "$log" 2>&1 || failing="$failing $f"
  done
  touch "$stamp"  # the findings of this run are the artifacts newer than this
  start=$(date +%s)
  runs=0 execs=0
  while :; do
    now=$(date +%s)
    left=$((seconds - (now - start)))
    [ "$left" -ge 1 ] || break
    echo "== $h: $left s ==" >> "$log"
    ASAN_OPTIONS=$asan "$exe" "${opts[@]}" -max_total_time="$left" "$corpus" "$here/corpus/$h" >> "$log" 2>&1
    rc=$?
    runs=$((runs + 1))
    e=$(grep -a 'stat::number_of_executed_units:' "$log" | tail -1 | awk '{print $2}')
    execs=$((execs + ${e:-0}))
    [ "$rc" -ne 0 ] && [ "${FUZZ_KEEP_GOING:-0}" = 1 ] && [ "$runs" -lt 20 ] || break
  done
  elapsed=$(( $(date +%s) - start ))
  [ "$elapsed" -gt 0 ] || elapsed=1
  last=$(grep -aE '^#[0-9]+.*cov: [0-9]+' "$log" | tail -1)
  cov=$(sed -nE 's/.* cov: ([0-9]+).*/\1/p' <<< "$last")
  ft=$(sed -nE 's/.* ft: ([0-9]+).*/\1/p' <<< "$last")
  corp=$(sed -nE 's/.* corp: ([0-9]+\/[0-9]+[a-zA-Z]*).*/\1/p' <<< "$last")
  rss=$(grep -a 'stat::peak_rss_mb:' "$log" | awk '{print $2}' | sort -n | tail -1)
  findings=$(find "$crashes" -maxdepth 1 -type f -newer "$stamp" \
               \( -name 'crash-*' -o -name 'timeout-*' -o -name 'oom-*' -o -name 'leak-*' \) | sort)
  n=$(printf '%s' "$findings" | grep -c . || true)
  printf '%-15s %7s %10s %8s %6s %7s %7s %7s  %s\n' "$h" "$elapsed" "$execs" "$((execs / elapsed))" \
    "${cov:--}" "${ft:--}" "${corp:--}" "${rss:--}" "$n" >> "$summary"
  for f in $failing; do echo "    still failing: $f" >> "$summary"; done
  [ -z "$failing" ] || found_any=1
  for f in $findings; do echo "    $f" >> "$summary"; done
  # What the reports were (one line each: the sanitizer's or libFuzzer's SUMMARY).
  if [ "$n" -gt 0 ]; then
    grep -a -E '^SUMMARY: ' "$log" | sort | uniq -c | sed 's/^ */    /' >> "$summary"
  fi
  [ "$n" -eq 0 ] || found_any=1
  echo "$h: $elapsed s, $execs executions, cov ${cov:--}, ft ${ft:--}, $n finding(s) (log: $log)"
done
echo >> "$summary"
if [ "$found_any" -ne 0 ]; then
  echo "findings: copy each input to tests/fuzz/regressions/<harness>/ (tests/fuzz/README.md)" >> "$summary"
fi
cat "$summary"
exit "$found_any"
