# Shared by the POV-Ray comparison scripts (sourced; expects $build, $threads, $width,
# $height, $warmup and $runs to be set).

# The machine, the tools' versions and the settings, one line each.
machine_lines() {
  echo "machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2- | sed 's/^ //')"
  echo "povray: $(povray --version 2>&1 | grep -m1 'POV-Ray')"
  echo "hyperfine: $(hyperfine --version)"
}

# POV-Ray on all threads, no anti-aliasing, no display, linear PNG: pov IN.pov OUT.png W H [options]
pov() {
  local in=$1 png=$2 w=$3 h=$4
  shift 4
  povray "+I$in" "+O$png" "+W$w" "+H$h" -A "+WT$threads" -D +FN File_Gamma=1.0 "$@"
}

# Converts scene JSON to NAME.pov, times illum against POV-Ray side by side (NAME.hyperfine.json),
# runs POV-Ray once more for its statistics (NAME.povray.log) and compares the two pictures
# (NAME.diff.json, NAME-diff.png): time_scene NAME JSON
time_scene() {
  local scene=$1 json=$2
  "$build/scene_to_pov" "$json" "$scene.pov" --width "$width" --height "$height" | tee "$scene.convert.txt" >&2
  local illum_cmd="'$build/illum' render '$json' -o '$scene-illum.png' --width $width --height $height -q"
  local pov_cmd="povray '+I$scene.pov' '+O$scene-povray.png' +W$width +H$height -A +WT$threads -D +FN File_Gamma=1.0 -GA"
  echo "== $scene (load $(cut -d' ' -f1 /proc/loadavg))" >&2
  hyperfine --style basic --warmup "$warmup" --runs "$runs" --export-json "$scene.hyperfine.json" \
    -n illum "$illum_cmd" -n povray "$pov_cmd" >&2
  pov "$scene.pov" "$scene-povray.png" "$width" "$height" >"$scene.povray.log" 2>&1
  "$build/image_diff" "$scene-illum.png" "$scene-povray.png" --json --diff "$scene-diff.png" \
    >"$scene.diff.json"
}
