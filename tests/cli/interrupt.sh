#!/usr/bin/env bash
# Ctrl-C (SIGINT) stops a long render cleanly: exit code 130, one message, no output file
# and no temporary file left behind. Usage: interrupt.sh ILLUM SOURCE_DIR SCRATCH_DIR
set -u
illum=$1 src=$2 tmp=$3
rm -rf "$tmp" && mkdir -p "$tmp" && cd "$tmp"
fail=0
# Long enough to be interrupted: many soft-shadow rays at a large size.
cat > slow.json <<'JSON'
{"raytrace": {"shadows": true, "samples": 16},
 "lights": [{"position": [4, 4, 6], "radius": 1, "samples": 64}],
 "objects": [{"shape": "plane", "size": 20, "material": {"reflection": 0.5}},
             {"shape": "sphere", "center": [0, 0, 1], "material": {"reflection": 0.5}}]}
JSON
"$illum" render slow.json -o out.png --width 1920 --height 1080 -q 2>err.txt &
pid=$!
sleep 1
kill -INT $pid
wait $pid; rc=$?
[ $rc = 130 ] || { echo "FAIL: exit code $rc after SIGINT, expected 130"; fail=1; }
grep -q "interrupted" err.txt || { echo "FAIL: no 'interrupted' message"; cat err.txt; fail=1; }
[ ! -e out.png ] || { echo "FAIL: an output file was left"; fail=1; }
ls | grep -q "tmp-" && { echo "FAIL: a temporary file was left"; ls; fail=1; }
[ $fail = 0 ] && echo "ok: SIGINT stops the render, exit 130, nothing written"
exit $fail
