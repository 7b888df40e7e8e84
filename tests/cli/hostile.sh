#!/usr/bin/env bash
# illum under hostile input (issue 11): the reproducers of the issue, endless inputs, outputs
# that are inputs, and a sweep of random valid-looking scenes with every numeric field at its
# boundaries. Each run must end (rc 0 or 1; 2 for bad options) with no crash, no hang and, on
# error, one short located message. Usage: hostile.sh ILLUM SOURCE_DIR SCRATCH_DIR
set -u
illum=$1 src=$2 tmp=$3
rm -rf "$tmp" && mkdir -p "$tmp" && cd "$tmp"
fail=0
small=(--width 64 --height 48 -q)

# expect NAME RC PATTERN -- command...: the exit code, and a one-line message matching PATTERN.
expect() {
  local name=$1 want=$2 pattern=$3; shift 4
  timeout 60 "$@" >out.txt 2>err.txt; local rc=$?
  if [ "$rc" != "$want" ]; then echo "FAIL: $name: exit $rc, expected $want"; cat err.txt; fail=1; return; fi
  if [ -n "$pattern" ] && ! grep -qE -- "$pattern" err.txt; then echo "FAIL: $name: message"; cat err.txt; fail=1; return; fi
  if [ "$want" != 0 ] && [ "$(wc -l <err.txt)" -gt 3 -o ! -s err.txt ]; then echo "FAIL: $name: message of $(wc -l <err.txt) lines"; cat err.txt; fail=1; return; fi
  echo "ok: $name"
}

# 1. The reproducers of the issue.
echo '{"camera": {"position": [1e19,0,0]}, "objects": [{"shape": "sphere"}]}' > far.json
expect "camera at 1e19" 1 'far.json:1:26: "position\[0\]" must be in \[-1e\+06,1e\+06\]' -- "$illum" render far.json -o o.png "${small[@]}"
expect "decompose, camera at 1e19" 1 'far.json:1:26:' -- "$illum" decompose far.json -o o.png "${small[@]}"
echo '{"camera": {"dist": 1e20}, "objects": [{"shape": "cube"}]}' > dist.json
expect "camera dist 1e20" 1 'dist.json:1:21: "dist" must be in' -- "$illum" render dist.json -o o.png "${small[@]}"
echo '{"camera": {"target": [-3e38,0,1]}, "raytrace": {"samples": 5}, "objects": [{"shape": "sphere"}]}' > target.json
expect "target -3e38" 1 'target.json:1:24:' -- "$illum" render target.json -o o.png "${small[@]}"
echo '{"objects": [{"shape": "sphere", "radius": 1e-30}, {"shape": "sphere", "radius": 1e-30}]}' > tiny.json
expect "spheres of radius 1e-30" 1 'tiny.json:1:44: "radius" must be in \[1e-06,1e\+06\]' -- "$illum" render tiny.json -o o.png "${small[@]}"
echo '{"camera": {"position": [0,0,5], "target": [0,0,0]}, "overlays": [{"type": "point", "position": [1e9,0,0]}]}' > point.json
expect "point overlay at 1e9" 1 'point.json:1:98:' -- "$illum" render point.json -o o.png "${small[@]}"
echo '{"camera": {"position": [0,0.5,0], "target": [0,0,0], "up": [0,0,1]}, "overlays": [{"type": "arrow", "from": [0,-1e6,0], "to": [0,0,1e6]}, {"type": "axes", "length": 1e6}]}' > arrow.json
expect "arrow of 1e6, seen from 0.5 (clipped)" 0 '' -- "$illum" render arrow.json -o arrow.png "${small[@]}"
expect "arrow of 1e6 with --renderer gl" 0 '' -- "$illum" render arrow.json -o arrow-gl.png "${small[@]}" --renderer gl
expect "/dev/zero" 1 '^illum: /dev/zero: not a regular file' -- "$illum" render /dev/zero -o o.png "${small[@]}"
expect "/dev/urandom" 1 'not a regular file' -- "$illum" render /dev/urandom -o o.png "${small[@]}"
expect "stdin from /dev/zero (a size limit)" 1 '^illum: <stdin>: larger than the limit of 2 MiB' -- \
  bash -c "\"$illum\" render - -o o.png --max-input-size 2 -q </dev/zero"
expect "stdin from /dev/urandom" 1 '^illum: <stdin>' -- bash -c "\"$illum\" render - -o o.png --max-input-size 2 -q </dev/urandom"
echo '{"objects": [{"shape": "sphere"}]}' | timeout 60 "$illum" render - -o stdin.png "${small[@]}" && [ -s stdin.png ] \
  && echo "ok: a scene on standard input" || { echo "FAIL: scene on stdin"; fail=1; }
head -c 3000000 /dev/zero > big.json
expect "a file over --max-input-size" 1 'big.json: larger than the limit of 2 MiB \(--max-input-size raises it\)' -- "$illum" render big.json -o o.png --max-input-size 2 -q
mkfifo pipe.json; (echo '{"objects": [{"shape": "sphere"}]}' > pipe.json) & writer=$!
expect "a scene through a named pipe" 0 '' -- "$illum" render pipe.json -o pipe.png "${small[@]}"
kill $writer 2>/dev/null; wait $writer 2>/dev/null

# 2. Outputs that are inputs: refused as a usage error (2), the input untouched.
cp "$src/scenes/sphere.json" scene.json; cp scene.json scene.orig
expect "-o the scene itself" 2 '-o scene.json is the scene file itself' -- "$illum" render scene.json -o scene.json "${small[@]}"
ln -sf scene.json alias.png
expect "-o a link to the scene" 2 'is the scene file itself' -- "$illum" render scene.json -o alias.png "${small[@]}"
expect "decompose -o the scene" 2 'is the scene file itself' -- "$illum" decompose scene.json -o scene.json "${small[@]}"
expect "view --screenshot the scene" 2 'is the scene file itself' -- "$illum" view scene.json --screenshot scene.json
cmp -s scene.json scene.orig && echo "ok: the scene is untouched" || { echo "FAIL: the scene file was changed"; fail=1; }
printf 'v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n' > tri.obj; cp tri.obj tri.orig
echo '{"objects": [{"shape": "mesh", "file": "tri.obj"}]}' > withmesh.json
expect "-o the mesh the scene reads" 2 'is a file the scene reads \(./tri.obj\) itself' -- "$illum" render withmesh.json -o tri.obj "${small[@]}"
cmp -s tri.obj tri.orig && echo "ok: the mesh is untouched" || { echo "FAIL: the mesh file was changed"; fail=1; }
"$illum" render scene.json -o tex.png --width 8 --height 8 -q
echo '{"objects": [{"shape": "sphere", "material": {"texture": "tex.png"}}]}' > withtex.json
cp tex.png tex.orig
expect "-o the texture the scene reads" 2 'a file the scene reads' -- "$illum" render withtex.json -o tex.png "${small[@]}"
cmp -s tex.png tex.orig && echo "ok: the texture is untouched" || { echo "FAIL: the texture was changed"; fail=1; }

# 3. Usage errors exit 2, with the valid range or values; an unknown command names itself.
for bad in "--width 0" "--width 100000" "--spp -1" "--spp 0" "--spp 65537" "--renderer vulkan" "--shading flat" "--components foo" "--model gouraud"; do
  # shellcheck disable=SC2086
  expect "render $bad" 2 '^illum: --' -- "$illum" render scene.json -o o.png $bad
done
expect "an unknown command" 2 '^illum: unknown command "bogus"; expected one of: render, figure, decompose, view' -- "$illum" bogus
expect "view --width 0" 2 '^illum: --width' -- "$illum" view scene.json --width 0
expect "a large picture with GL beyond --max-memory" 2 'needs about [0-9]+ MiB of memory, more than --max-memory \(4096 MiB\)' -- \
  "$illum" render scene.json -o o.png --renderer gl --width 32768 --height 32768
[ ! -e o.png ] && echo "ok: no output from failed runs" || { echo "FAIL: o.png was written"; fail=1; }

# 4. A sweep of random scenes with boundary values in every field (tests/cli/hostile_scenes.py):
# every run ends, rc 0 or 1, no crash, messages short and located.
python3 "$src/tests/cli/hostile_scenes.py" 150 7 sweep >/dev/null
n=0 bad=0 rendered=0
for f in sweep/*.json; do
  n=$((n + 1))
  renderer=cpu; [ $((n % 5)) = 0 ] && renderer=gl
  timeout 60 "$illum" render "$f" -o sweep.png --width 16 --height 12 -q --renderer $renderer >/dev/null 2>err.txt; rc=$?
  lines=$(wc -l <err.txt)
  [ $rc = 0 ] && rendered=$((rendered + 1))
  if [ $rc != 0 ] && [ $rc != 1 ]; then echo "FAIL: $f ($renderer): exit $rc"; head -3 err.txt; bad=$((bad + 1)); continue; fi
  if [ $rc = 1 ] && { [ "$lines" -lt 1 ] || [ "$lines" -gt 3 ] || ! grep -q "^illum: $f" err.txt; }; then
    echo "FAIL: $f: message"; cat err.txt; bad=$((bad + 1))
  fi
done
[ $bad = 0 ] && echo "ok: $n random boundary scenes ($rendered rendered, the others refused), no crash, no hang, located messages" || fail=1
exit $fail
