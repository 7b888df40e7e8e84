#!/usr/bin/env bash
# Faults (issue 11): SIGKILL at random moments never leaves a named partial file, a full disk or a
# file size limit keeps the old file, two renders to one path leave one complete PNG, a
# read-only folder gives a clear error, SIGINT/SIGTERM end every stage within 0.5 s with exit
# 130 and no output, and a large picture is rendered in bounded memory.
# Usage: faults.sh ILLUM SOURCE_DIR SCRATCH_DIR
set -u
illum=$1 src=$2 tmp=$3
rm -rf "$tmp" && mkdir -p "$tmp" && cd "$tmp"
fail=0
valid_png() { python3 -c "import sys; sys.path.insert(0, '$src/tests/cli'); import png; w, h, rows = png.read(sys.argv[1]); sys.exit(0 if len(rows) == h and h > 0 else 1)" "$1" 2>/dev/null; }
no_temp() { ! ls -a "${1:-.}" | grep -q "\.tmp-"; }

cat > slow.json <<'JSON'
{"raytrace": {"shadows": true, "samples": 4},
 "lights": [{"position": [4, 4, 6], "radius": 1, "samples": 16}],
 "objects": [{"shape": "plane", "size": 20, "material": {"reflection": 0.5}},
             {"shape": "sphere", "center": [0, 0, 1], "material": {"reflection": 0.5}}]}
JSON
echo '{"objects": [{"shape": "sphere"}]}' > sphere.json
"$illum" render sphere.json -o old.png --width 32 --height 24 -q
cp old.png old.orig

# 1. SIGKILL at random moments: the output is absent, or complete; the old file is the old one
# or a complete new one; no temporary file.
for i in 1 2 3 4 5 6 7 8; do
  rm -f new.png; cp old.orig old.png
  "$illum" render slow.json -o new.png --width 320 --height 240 -q & a=$!
  "$illum" render slow.json -o old.png --width 320 --height 240 -q & b=$!
  sleep "0.$((RANDOM % 10))$((RANDOM % 10))"
  kill -KILL $a $b 2>/dev/null; wait $a $b 2>/dev/null
  if [ -e new.png ] && ! valid_png new.png; then echo "FAIL: SIGKILL left a partial new.png"; fail=1; fi
  if ! cmp -s old.png old.orig && ! valid_png old.png; then echo "FAIL: SIGKILL left a partial old.png"; fail=1; fi
  no_temp || { echo "FAIL: SIGKILL left a temporary file"; ls -a; fail=1; }
done
echo "ok: 8 runs killed at random moments left no partial file and no temporary file"

# 2. A file size limit (RLIMIT_FSIZE): a clear message, exit 1, the old file kept.
cp old.orig old.png
(ulimit -f 4; "$illum" render slow.json -o old.png --width 400 --height 300 -q 2>err.txt); rc=$?
[ $rc = 1 ] && grep -q "old.png: cannot write file: File too large" err.txt && cmp -s old.png old.orig && no_temp \
  && echo "ok: RLIMIT_FSIZE: 'File too large', exit 1, the old file kept" \
  || { echo "FAIL: RLIMIT_FSIZE (rc $rc)"; cat err.txt; fail=1; }

# 3. A full disk: a tiny tmpfs, when this runs as root and may mount one.
mkdir -p full
if [ "$(id -u)" = 0 ] && mount -t tmpfs -o size=64k tmpfs full 2>/dev/null; then
  "$illum" render sphere.json -o full/pic.png --width 32 --height 24 -q && cp full/pic.png pic.orig
  "$illum" render slow.json -o full/pic.png --width 640 --height 480 -q 2>err.txt; rc=$?
  [ $rc = 1 ] && grep -q "full/pic.png: cannot write file: No space left on device" err.txt && cmp -s full/pic.png pic.orig && no_temp full \
    && echo "ok: disk full: 'No space left on device', exit 1, the old file kept" \
    || { echo "FAIL: disk full (rc $rc)"; cat err.txt; ls -la full; fail=1; }
  umount full
else
  echo "note: not root or no tmpfs mount here; the full-disk case is covered by RLIMIT_FSIZE above"
fi

# 4. Two renders to the same path at once: one complete PNG, of one of the two sizes.
rm -f same.png
"$illum" render slow.json -o same.png --width 200 --height 150 -q & a=$!
"$illum" render slow.json -o same.png --width 160 --height 120 -q & b=$!
wait $a; ra=$?; wait $b; rb=$?
size=$(python3 -c "import struct; d=open('same.png','rb').read(); print('%dx%d' % struct.unpack('>II', d[16:24]))" 2>/dev/null)
[ $ra = 0 ] && [ $rb = 0 ] && valid_png same.png && { [ "$size" = 200x150 ] || [ "$size" = 160x120 ]; } && no_temp \
  && echo "ok: two renders to one path leave one complete PNG ($size)" || { echo "FAIL: concurrent renders ($ra $rb $size)"; fail=1; }

# 5. A read-only folder, as a user the permissions bind (root is not bound by them).
mkdir -p ro && cp sphere.json old.orig ro/ && cp old.orig ro/old.png && chmod 755 . && chmod 555 ro && chmod 644 ro/*
as_user=()
[ "$(id -u)" = 0 ] && as_user=(setpriv --reuid=65534 --regid=65534 --clear-groups)
"${as_user[@]}" "$illum" render ro/sphere.json -o ro/old.png --width 64 --height 48 -q 2>err.txt; rc=$?
[ $rc = 1 ] && grep -q "ro/old.png: cannot write file: Permission denied" err.txt && cmp -s ro/old.png old.orig \
  && echo "ok: read-only folder: 'Permission denied', exit 1, the old file kept" || { echo "FAIL: read-only folder (rc $rc)"; cat err.txt; fail=1; }
chmod 755 ro

# 6. SIGINT and SIGTERM at each stage: exit 130 within 0.5 s, no output, no temporary file.
# stop_at NAME SIGNAL DELAY -- command: sends SIGNAL after DELAY seconds.
stop_at() {
  local name=$1 sig=$2 delay=$3; shift 4
  rm -f stage.png
  "$@" 2>err.txt & local pid=$!
  sleep "$delay"
  local t0; t0=$(date +%s%N)
  kill -"$sig" $pid 2>/dev/null; wait $pid; local rc=$?
  local ms=$(( ($(date +%s%N) - t0) / 1000000 ))
  if [ $rc = 130 ] && [ $ms -le 500 ] && [ ! -e stage.png ] && no_temp && grep -q "interrupted; no output written" err.txt; then
    echo "ok: SIG$sig while $name: exit 130 after $ms ms, nothing written"
  else
    echo "FAIL: SIG$sig while $name: exit $rc after $ms ms"; cat err.txt; ls; fail=1
  fi
}
mkfifo slowpipe.json
(sleep 30) > slowpipe.json & holder=$!   # a writer that never writes: illum waits in read()
stop_at "reading a pipe" INT 0.5 -- "$illum" render slowpipe.json -o stage.png -q
kill $holder 2>/dev/null; wait $holder 2>/dev/null
# 50 MB of JSON: a million point overlays (about 4 s of parsing and building).
python3 -c "import sys; sys.stdout.write('{\"overlays\": [' + ','.join(['{\"type\": \"point\", \"position\": [0.5, 0.25, 0.125]}'] * 1000000) + ']}')" > parse.json
stop_at "parsing 50 MB of JSON" INT 0.8 -- "$illum" render parse.json -o stage.png -q --width 16 --height 12
rm -f parse.json
echo '{"objects": [{"shape": "torus", "resolution": 4096}]}' > heavy.json
stop_at "tessellating 16 million triangles" TERM 0.3 -- "$illum" render heavy.json -o stage.png -q
echo '{"objects": [{"shape": "cube", "resolution": 1000}]}' > cube.json
stop_at "building the BVH of 12 million triangles" INT 2 -- "$illum" render cube.json -o stage.png -q --width 64 --height 48
stop_at "rendering" INT 0.5 -- "$illum" render slow.json -o stage.png -q --width 1920 --height 1080
echo '{"objects": [{"shape": "torus", "resolution": 2048}]}' > glheavy.json
stop_at "drawing 4 million triangles with GL" TERM 0.5 -- "$illum" render glheavy.json -o stage.png -q --renderer gl
stop_at "rendering a decomposition" INT 0.5 -- "$illum" decompose slow.json -o stage.png -q --width 800 --height 600
stop_at "rendering and encoding 8192x8192 in bands" TERM 1.5 -- "$illum" render sphere.json -o stage.png -q --width 8192 --height 8192

# 7. A picture larger than its memory: 8192 x 8192 held whole would take about 1.3 GB; streamed
# in bands it stays small.
w=8192 h=8192 limit=400000
# Under AddressSanitizer (make asan, unoptimised): a smaller picture, still two bands, and room
# for its shadow memory and quarantine.
ldd "$illum" | grep -q libasan && w=2048 h=4096 limit=1200000
/usr/bin/time -f "%M" -o rss.txt "$illum" render sphere.json -o big.png --width $w --height $h -q; rc=$?
rss=$(tail -1 rss.txt)
[ $rc = 0 ] && [ "$rss" -lt $limit ] && valid_png big.png \
  && echo "ok: ${w}x$h rendered in $((rss / 1024)) MB of memory" || { echo "FAIL: ${w}x$h: rc $rc, $rss KB"; fail=1; }
exit $fail
