#!/usr/bin/env bash
# Bad scene files make `illum render` fail cleanly: exit status 1, exactly one line on
# stderr naming bad.json:LINE:COL: at the offending value or key, and no output image or
# temporary file left in the folder.
#
# usage: scene_errors.sh ILLUM_EXECUTABLE SOURCE_DIR SCRATCH_DIR
set -u

abs() { (cd "$(dirname "$1")" && echo "$(pwd)/$(basename "$1")"); }
illum=$(abs "$1")
src=$(cd "$2" && pwd)
scratch=$3
rm -rf "$scratch"
mkdir -p "$scratch"

failures=0
fail() {
  echo "FAIL [$case]: $*" >&2
  failures=$((failures + 1))
}

# check CASE EXPECTED_LOCATION EXPECTED_TEXT: bad.json must already be in $scratch/CASE.
check() {
  case=$1
  local where=$2 text=$3 dir="$scratch/$1"
  local before after
  before=$(cd "$dir" && ls -A | sort)
  (cd "$dir" && "$illum" render bad.json -o out.png --width 16 --height 12 -q \
     >"$scratch/$case.stdout" 2>"$scratch/$case.stderr")
  local rc=$?
  local err
  err=$(cat "$scratch/$case.stderr")
  [ "$rc" -eq 1 ] || fail "exit status $rc, expected 1 (stderr: $err)"
  local lines
  lines=$(printf '%s\n' "$err" | grep -c '')
  [ -n "$err" ] && [ "$lines" -eq 1 ] || fail "expected exactly one line on stderr, got: $err"
  case "$err" in
    *"bad.json:$where: "*) ;;
    *) fail "expected bad.json:$where: in: $err" ;;
  esac
  case "$err" in
    *"$text"*) ;;
    *) fail "expected \"$text\" in: $err" ;;
  esac
  [ ! -e "$dir/out.png" ] || fail "out.png was written"
  after=$(cd "$dir" && ls -A | sort)
  [ "$before" = "$after" ] || fail "files left behind: $(comm -13 <(echo "$before") <(echo "$after") | tr '\n' ' ')"
}

new() { mkdir -p "$scratch/$1" && cat >"$scratch/$1/bad.json"; }

new malformed <<'EOF'
{
  "model": "course",
  "objects": [
    {"shape": "sphere" "radius": 1}
  ]
}
EOF
check malformed 4:24 "expected ',' or '}'"

new trailing-comma <<'EOF'
{
  "model": "course",
}
EOF
check trailing-comma 3:1 "expected '\"' to start a key"

new wrong-type <<'EOF'
{
  "objects": [
    {"shape": "sphere",
     "radius": "big"}
  ]
}
EOF
check wrong-type 4:16 '"radius" must be a number, got string'

new unknown-key <<'EOF'
{
  "objects": [
    {"shape": "sphere", "radus": 1}
  ]
}
EOF
check unknown-key 3:25 'unknown key "radus"'

new out-of-range <<'EOF'
{
  "objects": [
    {"shape": "sphere",
     "material": {"color": [1, 0, 0], "shine": 1.5}}
  ]
}
EOF
check out-of-range 4:48 '"shine" must be in [0,1], got 1.5'

new array-length <<'EOF'
{
  "camera": {"position": [5, 5]}
}
EOF
check array-length 2:26 '"position" must be an array of 3 numbers'

new unknown-model <<'EOF'
{"model": "gouraud"}
EOF
check unknown-model 1:11 'unknown model "gouraud"'

new missing-mesh <<'EOF'
{
  "objects": [
    {"shape": "mesh",
      "file": "missing.obj"}
  ]
}
EOF
check missing-mesh 4:15 'cannot load mesh "missing.obj"'

new broken-mesh <<'EOF'
{
  "objects": [{"shape": "mesh", "file": "broken.obj"}]
}
EOF
printf 'v 0 0 0\nv 1 0 0\nl 1 2\n' >"$scratch/broken-mesh/broken.obj"
check broken-mesh 2:41 'cannot load mesh "broken.obj"'

# A good scene in the same conditions renders (so the checks above are not vacuous).
case=good
mkdir -p "$scratch/good"
cp "$src/scenes/sphere.json" "$scratch/good/good.json"
(cd "$scratch/good" && "$illum" render good.json -o out.png --width 16 --height 12 -q) \
  || fail "good scene: exit status $?"
[ -s "$scratch/good/out.png" ] || fail "good scene: no out.png"

if [ "$failures" -ne 0 ]; then
  echo "$failures failure(s)" >&2
  exit 1
fi
echo "scene_errors: all checks passed"
