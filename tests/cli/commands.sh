#!/usr/bin/env bash
# The illum command line: help, exit codes (0 ok, 1 bad input, 2 bad usage), outputs.
# Usage: commands.sh ILLUM SOURCE_DIR SCRATCH_DIR
set -u
illum=$1 src=$2 tmp=$3
rm -rf "$tmp" && mkdir -p "$tmp" && cd "$tmp"
fail=0
check() {  # check NAME EXPECTED_RC ACTUAL_RC
  if [ "$2" != "$3" ]; then echo "FAIL: $1: exit $3, expected $2"; fail=1; else echo "ok: $1"; fi
}
png_size() { python3 -c "import struct,sys;d=open(sys.argv[1],'rb').read(24);print('%dx%d'%struct.unpack('>II',d[16:24]))" "$1"; }

"$illum" --help >help.txt; check "--help" 0 $?
grep -q "render" help.txt && grep -q "figure" help.txt && grep -q "decompose" help.txt || { echo "FAIL: help lists the commands"; fail=1; }
for code in "0 success" "1 bad input" "2 bad usage" "3 internal error" "130 interrupted"; do
  grep -q "$code" help.txt || { echo "FAIL: help documents exit code $code"; fail=1; }
done
for c in render figure decompose; do "$illum" $c --help >/dev/null; check "$c --help" 0 $?; done
"$illum" >/dev/null 2>&1; check "no subcommand" 2 $?
"$illum" render 2>/dev/null; check "render without scene" 2 $?
"$illum" render "$src/scenes/sphere.json" 2>/dev/null; check "render without -o" 2 $?
"$illum" render "$src/scenes/sphere.json" -o a.png --width abc 2>/dev/null; check "non-numeric width" 2 $?
"$illum" frobnicate 2>/dev/null; check "unknown command" 2 $?

"$illum" render "$src/scenes/sphere.json" -o sphere.png; check "render" 0 $?
[ "$(png_size sphere.png)" = "800x600" ] || { echo "FAIL: default size 800x600, got $(png_size sphere.png)"; fail=1; }
"$illum" render "$src/scenes/sphere.json" -o small.png --width 64 --height 48 --model opengl --components ambient,diffuse; check "render options" 0 $?
[ "$(png_size small.png)" = "64x48" ] || { echo "FAIL: --width/--height"; fail=1; }

"$illum" render "$src/scenes/sphere.json" -o bad.png --model gouraud 2>err.txt; check "bad model" 2 $?
grep -q "course, opengl, phong, blinn-phong" err.txt || { echo "FAIL: bad model lists the valid ones"; fail=1; }
"$illum" render "$src/scenes/sphere.json" -o bad.png --components ambient,glow 2>err.txt; check "bad component" 2 $?
"$illum" render "$src/scenes/sphere.json" -o bad.png --width 0 2>err.txt; check "zero width" 2 $?
[ "$(wc -l <err.txt)" = 1 ] || { echo "FAIL: one-line error"; cat err.txt; fail=1; }
"$illum" render missing.json -o bad.png 2>err.txt; check "missing scene" 1 $?
grep -q "missing.json" err.txt || { echo "FAIL: error names the file"; fail=1; }
"$illum" render "$src/scenes/sphere.json" -o /nonexistent-dir/x.png 2>err.txt; check "unwritable output" 1 $?
[ ! -e bad.png ] || { echo "FAIL: no output file on error"; fail=1; }

"$illum" figure shine -o shine.png; check "figure shine" 0 $?
[ "$(png_size shine.png)" = "1600x600" ] || { echo "FAIL: shine figure size"; fail=1; }
"$illum" figure falloff -o falloff.png --width 300 --height 200; check "figure falloff" 0 $?
"$illum" figure sunset -o x.png 2>/dev/null; check "unknown figure" 2 $?
"$illum" decompose "$src/scenes/sphere.json" -o dec.png --width 100 --height 80; check "decompose" 0 $?
[ "$(png_size dec.png)" = "400x80" ] || { echo "FAIL: decompose is four panels side by side"; fail=1; }

# An existing output survives a failed render untouched.
cp sphere.png keep.png
"$illum" render missing.json -o keep.png 2>/dev/null; check "failed render keeps old file" 1 $?
cmp -s sphere.png keep.png || { echo "FAIL: old output was modified"; fail=1; }
ls | grep -q tmp- && { echo "FAIL: temporary files left behind"; ls; fail=1; }
exit $fail
