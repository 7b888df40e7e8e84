#!/usr/bin/env bash
# Every example runs headless (ILLUM_SNAPSHOT) and draws what its comment says.
# Usage: examples.sh ILLUM SOURCE_DIR SCRATCH_DIR
set -u
illum=$1 src=$2 tmp=$3
rm -rf "$tmp" && mkdir -p "$tmp" && cd "$tmp"
bin=$(dirname "$illum")/examples
fail=0
for exe in "$bin"/example_*; do
  name=$(basename "$exe"); name=${name#example_}
  ILLUM_SNAPSHOT="$name.png" ILLUM_FRAMES=2 G3X_SNAPSHOT="$name.png" "$exe" || { echo "FAIL: $name exits non-zero"; fail=1; }
  [ -s "$name.png" ] || { echo "FAIL: $name wrote no picture"; fail=1; }
done
ILLUM_SNAPSHOT=x.png ILLUM_FRAMES=abc "$bin/example_01_ambient" 2>err.txt && { echo "FAIL: bad ILLUM_FRAMES accepted"; fail=1; }
grep -q ILLUM_FRAMES err.txt || { echo "FAIL: bad ILLUM_FRAMES message"; fail=1; }
PYTHONPATH="$src/tests/cli" python3 - <<'PY' || fail=1
import sys
from png import read, pixel
bad = []
# 01: ambient alone is flat: ambi·col = 0.5·(0.2, 0.5, 1) -> (26, 64, 128) over the whole disc.
a = read("01_ambient.png")
for (x, y) in ((200, 150), (190, 160), (212, 140)):
    if pixel(a, x, y) != (26, 64, 128): bad.append("01_ambient at %d,%d: %s" % (x, y, pixel(a, x, y)))
if pixel(a, 5, 5) != (0, 0, 0): bad.append("01_ambient background")
# 02: the lit side (towards the light, on the left) is brighter than the other.
d = read("02_diffuse.png")
if not pixel(d, 185, 150)[2] > pixel(d, 215, 150)[2] + 40: bad.append("02_diffuse: left %s right %s" % (pixel(d, 185, 150), pixel(d, 215, 150)))
# 03: the shine 0.99 sphere's highlight (4th sphere) is smaller than shine 0.8's (3rd).
s = read("03_specular.png")
def bright(x0, x1):
    return sum(1 for y in range(s[1]) for x in range(x0, x1) if pixel(s, x, y)[1] > 100)
if not bright(400, 520) > bright(520, 640) > 0: bad.append("03_specular highlight sizes %d %d" % (bright(400, 520), bright(520, 640)))
# 05: the two halves differ (Gouraud vs per pixel on the same mesh).
v = read("05_per_vertex_vs_per_pixel.png")
diff = sum(abs(v[2][y][x] - v[2][y][x + 3 * 260]) for y in range(100, 200) for x in range(3 * 150, 3 * 200))
if diff < 1000: bad.append("05: per-vertex and per-pixel halves are alike (%d)" % diff)
if bad: print("FAIL: " + "; ".join(bad)); sys.exit(1)
print("ok: examples draw what they say")
PY
exit $fail
