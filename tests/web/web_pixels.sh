#!/usr/bin/env bash
# The web page draws the same pixels as illum's renderers, in a real browser: serves the web
# build (build-web/site, `make web`) on 127.0.0.1, loads each scene through the page's contract
# (docs/web.md) in headless chromium (WebGL2 on SwiftShader), reads the canvas back as a PNG
# from the DOM, and compares it with `illum render` (CPU: >= 99 % of pixels within 3/255, as
# the desktop GL renderer is held to) and `illum render --renderer gl` (reported).
# Exits 77 (a skip) when emscripten, chromium or the web build is missing.
# Usage: web_pixels.sh SOURCE_DIR BUILD_DIR SCRATCH_DIR [SCENE...]   (default: scenes/sphere.json)
set -euo pipefail
src=$(realpath "$1") build=$(realpath "$2") out=$3
shift 3
scenes=("$@")
[ ${#scenes[@]} -gt 0 ] || scenes=(scenes/sphere.json)
site=$src/build-web/site
command -v emcmake >/dev/null || { echo "SKIP: emscripten not installed (make deps)"; exit 77; }
chromium=$(command -v chromium || true)
[ -n "$chromium" ] || { echo "SKIP: chromium not installed (apt-get install chromium)"; exit 77; }
[ -f "$site/illum.js" ] || { echo "SKIP: no web build in $site (make web)"; exit 77; }
rm -rf "$out"; mkdir -p "$out"; out=$(realpath "$out")
w=160 h=120

# A free loopback port, and a server for the site that stops with this script.
port=$(python3 -c 'import socket; s=socket.socket(); s.bind(("127.0.0.1",0)); print(s.getsockname()[1])')
# The site is served from a copy, beside a bad scene of the test's own.
cp -r "$site" "$out/site"
printf '{\n  "lights": [{"position": [1, 2, "three"]}]\n}\n' >"$out/site/scenes/bad-scene.json"
python3 -m http.server "$port" --bind 127.0.0.1 --directory "$out/site" >"$out/server.log" 2>&1 &
server=$!
trap 'kill $server 2>/dev/null || true' EXIT
for _ in $(seq 50); do
  python3 -c "import urllib.request; urllib.request.urlopen('http://127.0.0.1:$port/index.html')" \
    2>/dev/null && break
  sleep 0.1
done

status=0
# check NAME SCENE QUERY MIN_CPU [ILLUM_OPTIONS...]: the page at SCENE with the extra QUERY
# parameters against `illum render` with the same options: the CPU picture (>= MIN_CPU of the
# pixels within 3/255; "-": no CPU picture) and the desktop GL one (reported).
check() {
  local n=$1 scene=$2 query=$3 min=$4
  shift 4
  local url="http://127.0.0.1:$port/index.html?scene=$scene&width=$w&height=$h&readback=1$query"
  timeout 120 "$chromium" --headless=new --no-sandbox --use-gl=angle --use-angle=swiftshader \
    --enable-unsafe-swiftshader --virtual-time-budget=120000 --dump-dom "$url" \
    >"$out/$n.html" 2>"$out/$n.chromium.log" || true
  if ! grep -q 'data:image/png;base64,' "$out/$n.html"; then
    echo "FAIL $n: the page gave no picture; its status:"
    grep -o '<p id="illum-status"[^<]*' "$out/$n.html" || tail -5 "$out/$n.chromium.log"
    status=1
    return
  fi
  grep -o 'data:image/png;base64,[A-Za-z0-9+/=]*' "$out/$n.html" | head -1 |
    sed 's/^data:image\/png;base64,//' | base64 -d >"$out/web_$n.png"
  (cd "$src" && "$build/illum" render -q "$scene" -o "$out/gl_$n.png" --width $w --height $h \
    --renderer gl "$@")
  if [ "$min" != - ]; then
    (cd "$src" && "$build/illum" render -q "$scene" -o "$out/cpu_$n.png" --width $w --height $h "$@")
    echo "$n ($scene$query), web page against the CPU renderer:"
    python3 "$src/tests/web/compare_png.py" "$out/web_$n.png" "$out/cpu_$n.png" 3 "$min" || status=1
  fi
  echo "$n ($scene$query), web page against the desktop GL renderer:"
  python3 "$src/tests/web/compare_png.py" "$out/web_$n.png" "$out/gl_$n.png" 3 0 || true
}
for scene in "${scenes[@]}"; do
  check "$(basename "$scene" .json)" "$scene" "" 0.99
done
# The URL's model and components, as --model and --components (the first scene).
check blinn "${scenes[0]}" "&model=blinn-phong&components=diffuse,specular" 0.99 \
  --model blinn-phong --components diffuse,specular
# Per-vertex shading against the desktop GL renderer's (Gouraud differs from the CPU picture:
# only reported there).
check vertex "${scenes[0]}" "&shading=per-vertex" - --shading per-vertex

# expect_error NAME QUERY MESSAGE: the page refuses with MESSAGE as its status (window.illumError).
expect_error() {
  local n=$1 query=$2 message=$3
  timeout 120 "$chromium" --headless=new --no-sandbox --use-gl=angle --use-angle=swiftshader \
    --enable-unsafe-swiftshader --virtual-time-budget=120000 --dump-dom \
    "http://127.0.0.1:$port/index.html?$query" >"$out/$n.html" 2>"$out/$n.chromium.log" || true
  local got
  got=$(grep -o '<p id="illum-status"[^>]*class="error"[^>]*>[^<]*' "$out/$n.html" | sed 's/.*>//' || true)
  if [ "$got" = "$message" ]; then
    echo "ok $n: $got"
  else
    echo "FAIL $n: the page said \"$got\", expected \"$message\""
    status=1
  fi
}
# A bad scene: the command line's located message, word for word.
cli=$(cd "$out/site" && "$build/illum" render -q scenes/bad-scene.json -o "$out/bad.png" 2>&1 || true)
[ ! -e "$out/bad.png" ] || { echo "FAIL: illum render wrote a picture of a bad scene"; status=1; }
expect_error bad_scene "scene=scenes/bad-scene.json&width=$w&height=$h" "${cli#illum: }"
expect_error bad_width "scene=scenes/sphere.json&width=12x&height=$h" \
  'width must be a whole number from 1 to 16384, got "12x"'
expect_error huge_height "scene=scenes/sphere.json&width=$w&height=99999" \
  'height must be a whole number from 1 to 16384, got "99999"'
exit $status
