#!/usr/bin/env bash
# The GLUT subset of the libg3x layer: a course program that includes <GL/glut.h> itself builds
# with pkg-config as C99, C11 and C++, runs headless, and draws freeglut's shapes where the
# camera puts them (closed-form silhouettes of the sphere and the cube, points inside the
# others, nothing outside them) and its bitmap text at the raster position, also with the
# course model (G3X_MODEL=course); glutGet and the font metrics answer as freeglut's. A program
# compiled against the system's freeglut headers (when installed) links with libg3x.so and gets
# the same answers (the same ABI).
# Usage: g3x_glut.sh ILLUM SOURCE_DIR SCRATCH_DIR
set -u
illum=$1 src=$2 tmp=$3
build=$(dirname "$illum")
rm -rf "$tmp" && mkdir -p "$tmp" && cd "$tmp"
fail=0
source "$src/tests/cli/common.bash"
flags=$(g3x_flags "$build") || { echo "FAIL: pkg-config g3x"; exit 1; }
prog="$src/tests/g3x/programs/glut_shapes.c"
for std in c99 c11; do
  cc -std=$std -Wall -Wextra -Werror "$prog" $flags -o glut_$std || { echo "FAIL: glut_shapes.c as $std"; fail=1; }
done
c++ -x c++ -std=c++17 -Wall -Wextra -Werror "$prog" $flags -o glut_cpp || { echo "FAIL: glut_shapes.c as C++"; fail=1; }
# <GL/glut.h> and <GL/freeglut.h> are g3x's on its include path, and freeglut's own headers
# included after them add nothing that clashes.
cat > shadow.c <<'C'
#include <GL/freeglut.h>
#include <GL/glut.h>
#ifndef G3X_GLUT_H
#error "<GL/glut.h> is not g3x's"
#endif
#if __has_include(<GL/freeglut_std.h>)
#include <GL/freeglut_std.h>
#include <GL/freeglut_ext.h>
#endif
#include <g3x.h>
int main(void) { return glutBitmapHeight(GLUT_BITMAP_8_BY_13) == 14 && GLUT_KEY_F12 == 12 ? 0 : 1; }
C
for std in c99 c11; do
  cc -std=$std -Wall -Wextra -Werror shadow.c $flags -o shadow_$std && ./shadow_$std \
    || { echo "FAIL: g3x's <GL/glut.h> as $std"; fail=1; }
done
c++ -x c++ -std=c++17 -Wall -Wextra -Werror shadow.c $flags -o shadow_cpp && ./shadow_cpp \
  || { echo "FAIL: g3x's <GL/glut.h> as C++"; fail=1; }
[ $fail = 0 ] || exit 1

G3X_SNAPSHOT=c99.png ./glut_c99 >info.txt || { echo "FAIL: headless run"; exit 1; }
G3X_SNAPSHOT=c11.png ./glut_c11 >/dev/null && G3X_SNAPSHOT=cpp.png ./glut_cpp >/dev/null || fail=1
cmp -s c99.png c11.png && cmp -s c99.png cpp.png || { echo "FAIL: C99, C11 and C++ builds differ"; fail=1; }
# The course model's shader reads the shapes' client arrays too; the text stays unlit.
G3X_MODEL=course G3X_SNAPSHOT=course.png ./glut_c99 >/dev/null || { echo "FAIL: G3X_MODEL=course run"; fail=1; }

# The same font queries from a program built against freeglut's own headers, no g3x header.
if [ -e /usr/include/GL/freeglut_std.h ]; then
  cat > abi.c <<'C'
#include <GL/freeglut.h>
#include <stdio.h>
int main(void) {
  static const unsigned char text[] = "glut shapes\nline 2";
  printf("length %d height %d char %d\n", glutBitmapLength(GLUT_BITMAP_HELVETICA_18, text),
         glutBitmapHeight(GLUT_BITMAP_HELVETICA_18), glutBitmapWidth(GLUT_BITMAP_HELVETICA_18, 'g'));
  return 0;
}
C
  cc -std=c99 -Wall -Wextra -Werror -c abi.c -o abi.o && cc abi.o $flags -o abi && ./abi >abi.txt \
    || { echo "FAIL: a program built with freeglut's headers against libg3x.so"; fail=1; }
  grep -qF "$(cat abi.txt)" info.txt || { echo "FAIL: freeglut-built answers differ: $(cat abi.txt) / $(cat info.txt)"; fail=1; }
fi

PYTHONPATH="$src/tests/cli" python3 - <<'PY' || fail=1
import math, sys
from png import read
W, H = 480, 360
bad = []
info = open("info.txt").read().split()
v = {info[i]: info[i + 1:i + 3] for i in range(0, len(info), 1) if not info[i].lstrip("-").isdigit()}
num = lambda k, i=0: int(v[k][i])
# freeglut's answers: Helvetica 18's line height is 23; the window is the drawing area.
if num("height") != 23: bad.append("glutBitmapHeight %d (freeglut: 23)" % num("height"))
if (num("window"), num("window", 1), num("screen"), num("screen", 1)) != (W, H, W, H):
    bad.append("glutGet window/screen size " + " ".join(v["window"] + v["screen"]))
if num("win") != 1 or num("mods") != 0 or num("elapsed") < 0: bad.append("glutGetWindow/Modifiers/ELAPSED_TIME")
length, gwidth = num("length"), num("char")
if not (40 < length < 200 and 5 <= gwidth <= 16): bad.append("text length %d, 'g' %d" % (length, gwidth))

w, h, rows = read("c99.png")
if (w, h) != (W, H): print("FAIL: size %dx%d" % (w, h)); sys.exit(1)
px = lambda x, y: tuple(rows[y][3 * x:3 * x + 3])  # y from the top

def kind(p):
    r, g, b = p
    if p == (0, 0, 0): return "bkg"
    if r > 200 and 90 < g < 160 and b < 30: return "text"
    if g == 0 and b == 0: return "sphere"
    if r == 0 and b == 0: return "cube"
    if r == 0 and g == 0: return "cone"
    if b == 0 and r == g: return "torus"
    if g == 0 and r == b: return "cylinder"
    if r == 0 and g == b: return "dodecahedron"
    if r == g == b: return "icosahedron"
    return "other"

# The camera: gluLookAt((0,-12,3), (0,0,0.75), z up), gluPerspective(30°, 4/3, 1, 100).
eye, tar = (0.0, -12.0, 3.0), (0.0, 0.0, 0.75)
sub = lambda a, b: tuple(a[i] - b[i] for i in range(3))
dot = lambda a, b: sum(a[i] * b[i] for i in range(3))
cross = lambda a, b: (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])
unit = lambda a: tuple(c / math.sqrt(dot(a, a)) for c in a)
f = unit(sub(tar, eye)); r = unit(cross(f, (0, 0, 1))); u = cross(r, f)
t = math.tan(math.radians(15.0)); aspect = W / H

def ray(wx, wy):  # window coordinates, y up
    x, y = (2 * wx / W - 1) * t * aspect, (2 * wy / H - 1) * t
    return unit(tuple(f[i] + x * r[i] + y * u[i] for i in range(3)))

def project(p):  # -> (x, y from the top) in pixels
    d = sub(p, eye)
    z = dot(d, f)
    return (W / 2 * (1 + dot(d, r) / (z * t * aspect)), H / 2 * (1 - dot(d, u) / (z * t))), z

pixel = 2 * t / H  # a pixel's size at unit depth
# The sphere: radius 0.8 at (-2.4, 0, -1), 48 x 24 facets inside the true sphere, outside the
# sphere of radius 0.8·cos(π/48)·cos(π/24).
C, R = (-2.4, 0.0, -1.0), 0.8
Rin = R * math.cos(math.pi / 48) * math.cos(math.pi / 24)
depth = dot(sub(C, eye), f)
margin = 1.5 * pixel * depth
inside = outside = 0
(cx, cy), _ = project(C)
for y in range(int(cy - 80), int(cy + 80)):
    for x in range(int(cx - 80), int(cx + 80)):
        d = ray(x + 0.5, H - 1 - y + 0.5)
        oc = sub(C, eye)
        dist = math.sqrt(max(dot(oc, oc) - dot(oc, d) ** 2, 0))
        k = kind(px(x, y))
        if dist < Rin - margin:
            inside += 1
            if k != "sphere": bad.append("sphere pixel (%d,%d) is %s" % (x, y, k)); break
        elif dist > R + margin and k == "sphere":
            bad.append("red outside the sphere at (%d,%d)" % (x, y)); break
        elif dist > R + margin: outside += 1
if inside < 2000: bad.append("sphere: only %d inside pixels checked" % inside)
# The cube: edge 1.2 at (0, 0, -1), exact: a slab test for rays a little inside each pixel.
lo, hi = (-0.6, -0.6, -1.6), (0.6, 0.6, -0.4)
def hits(d):
    t0, t1 = 0.0, 1e9
    for i in range(3):
        if abs(d[i]) < 1e-12:
            if not lo[i] <= eye[i] <= hi[i]: return False
            continue
        a, b = (lo[i] - eye[i]) / d[i], (hi[i] - eye[i]) / d[i]
        t0, t1 = max(t0, min(a, b)), min(t1, max(a, b))
    return t0 <= t1
cube_in = 0
(cx, cy), _ = project((0.0, 0.0, -1.0))
for y in range(int(cy - 70), int(cy + 70)):
    for x in range(int(cx - 70), int(cx + 70)):
        hs = [hits(ray(x + 0.5 + dx, H - 1 - y + 0.5 + dy)) for dx in (-0.45, 0.45) for dy in (-0.45, 0.45)]
        k = kind(px(x, y))
        if all(hs):
            cube_in += 1
            if k != "cube": bad.append("cube pixel (%d,%d) is %s" % (x, y, k)); break
        elif not any(hs) and k == "cube":
            bad.append("green outside the cube at (%d,%d)" % (x, y)); break
if cube_in < 2000: bad.append("cube: only %d inside pixels checked" % cube_in)
# The other shapes: points inside them, the torus's hole, and each colour only near its shape
# (bounding spheres: centre, radius).
spots = [((2.4, 0, -1.2), "cone"), ((0, 0, 0.9), "cylinder"), ((2.4, 0, 0.9), "dodecahedron"),
         ((0, 0, 2.6), "icosahedron"), ((-2.4, 0, 0.9), "bkg"), ((-3.0, 0, 0.9), "torus"),
         ((-1.8, 0, 0.9), "torus"), ((-2.4, 0, 1.5), "torus"), ((-2.4, 0, 0.3), "torus")]
for p, want in spots:
    (x, y), _ = project(p)
    k = kind(px(int(x), int(y)))
    if k != want: bad.append("%s expected at %s, got %s" % (want, p, k))
bounds = {"sphere": ((-2.4, 0, -1), 0.8), "cube": ((0, 0, -1), 0.6 * math.sqrt(3)), "cone": ((2.4, 0, -1.0), 0.99),
          "torus": ((-2.4, 0, 0.9), 0.8), "cylinder": ((0, 0, 0.9), 0.65), "dodecahedron": ((2.4, 0, 0.9), 0.78),
          "icosahedron": ((0, 0, 2.6), 0.6)}
count = {}
text = []
for y in range(H):
    for x in range(W):
        k = kind(px(x, y))
        count[k] = count.get(k, 0) + 1
        if k == "text": text.append((x, H - 1 - y)); continue
        if k == "other": bad.append("a colour of no shape at (%d,%d): %s" % (x, y, px(x, y))); continue
        if k == "bkg": continue
        c, rad = bounds[k]
        (bx, by), z = project(c)
        if math.hypot(x + 0.5 - bx, y + 0.5 - by) > 1.1 * rad / (z * pixel) + 2:
            bad.append("%s colour far from it at (%d,%d)" % (k, x, y))
for k in bounds:
    if count.get(k, 0) < 300: bad.append("%s: %d pixels" % (k, count.get(k, 0)))
# The text: raster position (10, H-24), Helvetica 18 (line height 23), orange: the first line
# from x = 10 to about 10 + glutBitmapLength, the second one back at x = 10, 23 pixels lower.
line1 = [p for p in text if H - 24 - 6 <= p[1] < H - 24 + 18]
line2 = [p for p in text if H - 47 - 6 <= p[1] < H - 47 + 18]
if len(line1) + len(line2) != len(text): bad.append("text pixels outside the two lines")
if len(line1) < 150 or len(line2) < 80: bad.append("text: %d and %d pixels" % (len(line1), len(line2)))
else:
    if not (8 <= min(p[0] for p in line1) <= 14 and 8 <= min(p[0] for p in line2) <= 14):
        bad.append("text lines do not start at x = 10")
    if not (10 + length - 8 <= max(p[0] for p in line1) <= 10 + length + 2):
        bad.append("first line ends at x = %d, glutBitmapLength %d" % (max(p[0] for p in line1), length))
# G3X_MODEL=course: the same pixels of text, and the shapes at the same points (in the course
# model's colours, not pure hues: its specular term is the light's colour).
w2, h2, rows2 = read("course.png")
course = [(x, H - 1 - y) for y in range(h2) for x in range(w2) if kind(tuple(rows2[y][3 * x:3 * x + 3])) == "text"]
if sorted(course) != sorted(text): bad.append("G3X_MODEL=course: %d text pixels, not %d" % (len(course), len(text)))
for p, want in spots:
    (x, y), _ = project(p)
    k = kind(tuple(rows2[int(y)][3 * int(x):3 * int(x) + 3]))
    if (k == "bkg") != (want == "bkg"): bad.append("G3X_MODEL=course: %s expected at %s, got %s" % (want, p, k))
if bad: print("FAIL: " + "; ".join(bad[:12])); sys.exit(1)
print("ok: %d sphere and %d cube pixels where the camera puts them, 5 more shapes, %d text pixels"
      % (inside, cube_in, len(text)))
PY
[ $fail = 0 ] && echo "ok: a GLUT-calling libg3x program builds as C99, C11, C++ and draws freeglut's shapes and text"
exit $fail
