#!/usr/bin/env bash
# On a terminal, a render longer than about a second shows a progress bar with the time
# left; a short one, or one whose stderr is not a terminal, prints nothing.
# Usage: progress.sh ILLUM SOURCE_DIR SCRATCH_DIR
set -u
illum=$1 src=$2 tmp=$3
rm -rf "$tmp" && mkdir -p "$tmp" && cd "$tmp"
command -v script >/dev/null || { echo "SKIP: script (util-linux) not installed"; exit 77; }
fail=0
cat > slow.json <<'JSON'
{"raytrace": {"shadows": true, "samples": 4},
 "lights": [{"position": [4, 4, 6], "radius": 1, "samples": 16}],
 "objects": [{"shape": "plane", "size": 20}, {"shape": "sphere", "center": [0, 0, 1]}]}
JSON
# `script` gives the command a terminal.
script -qec "'$illum' render slow.json -o slow.png --width 800 --height 600" /dev/null >tty.txt 2>&1
grep -q "rendering \[" tty.txt && grep -q "left" tty.txt && grep -q "100%" tty.txt \
  || { echo "FAIL: no progress bar on a terminal"; cat -v tty.txt | head -5; fail=1; }
"$illum" render slow.json -o slow2.png --width 800 --height 600 2>notty.txt
[ ! -s notty.txt ] || { echo "FAIL: output when stderr is not a terminal"; cat notty.txt; fail=1; }
script -qec "'$illum' render '$src/scenes/sphere.json' -o quick.png --width 64 --height 48" /dev/null >quick.txt 2>&1
grep -q "rendering \[" quick.txt && { echo "FAIL: a short render showed a progress bar"; fail=1; }
[ $fail = 0 ] && echo "ok: progress bar on terminals for long renders only"
exit $fail
