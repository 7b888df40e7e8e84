#!/usr/bin/env bash
# illum render --renderer gl from the command line: it renders headless, and says what the
# OpenGL picture leaves out (ray-traced effects, surface detail), and nothing for a plain scene.
# Usage: gl_render.sh ILLUM SOURCE_DIR SCRATCH_DIR
set -u
illum=$1 src=$2 tmp=$3
rm -rf "$tmp" && mkdir -p "$tmp" && cd "$tmp"
fail=0

"$illum" render "$src/scenes/textures.json" -o gl.png --renderer gl --width 64 --height 48 2>notes.txt
rc=$?
[ $rc = 0 ] || { echo "FAIL: render --renderer gl: exit $rc"; cat notes.txt; fail=1; }
[ -s gl.png ] || { echo "FAIL: no picture"; fail=1; }
grep -q "shadows, mirrors and refraction need the CPU renderer" notes.txt || { echo "FAIL: no note on ray tracing"; fail=1; }
grep -q "textures, bump and normal maps need the CPU renderer" notes.txt || { echo "FAIL: no note on textures"; fail=1; }
"$illum" render "$src/scenes/textures.json" -o gl.png --renderer gl --width 64 --height 48 -q 2>notes.txt
[ -s notes.txt ] && { echo "FAIL: -q still prints notes: $(cat notes.txt)"; fail=1; }
"$illum" render "$src/scenes/sphere.json" -o gl.png --renderer gl --width 64 --height 48 2>notes.txt
[ -s notes.txt ] && { echo "FAIL: notes for a plain scene: $(cat notes.txt)"; fail=1; }
[ $fail = 0 ] && echo "ok: render --renderer gl and its notes"
exit $fail
