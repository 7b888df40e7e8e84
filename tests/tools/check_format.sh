#!/usr/bin/env bash
# Checks that every C and C++ source of the project is formatted by .clang-format (`make
# format` formats them). Lists the files that are not, with the first differing lines.
# Usage: tests/tools/check_format.sh SOURCE_DIR [--fix]
set -euo pipefail
src=$(realpath "$1")
cd "$src"
command -v clang-format >/dev/null || { echo "SKIP: clang-format not installed"; exit 77; }
files=()
if [ -d .git ] && command -v git >/dev/null; then
  mapfile -t files < <(git ls-files '*.cpp' '*.h' '*.c' 2>/dev/null | grep -v -E '^tests/fuzz/(corpus|regressions)/' || true)
fi
if [ ${#files[@]} -eq 0 ]; then  # not a git checkout (or git refuses it): the source folders
  mapfile -t files < <(find src include apps tests examples bench \( -name '*.cpp' -o -name '*.h' -o -name '*.c' \) \
                         -not -path 'tests/fuzz/corpus/*' -not -path 'tests/fuzz/regressions/*' | sort)
fi
if [ "${2:-}" = "--fix" ]; then
  clang-format -i "${files[@]}"
  echo "formatted ${#files[@]} files"
  exit 0
fi
[ ${#files[@]} -gt 100 ] || { echo "only ${#files[@]} sources found in $src"; exit 1; }
bad=0
for f in "${files[@]}"; do
  if ! diff -q "$f" <(clang-format "$f") >/dev/null; then
    echo "not formatted: $f"
    { diff "$f" <(clang-format "$f") || true; } | head -6 | sed 's/^/    /' || true
    bad=$((bad + 1))
  fi
done
if [ $bad -gt 0 ]; then echo "$bad of ${#files[@]} files are not formatted; run make format"; exit 1; fi
echo "all ${#files[@]} files formatted"
