# Shared steps of the shell tests (sourced, not a test itself: the tests are tests/cli/*.sh).

# g3x_flags BUILD_DIR: the compiler and linker flags of a libg3x program from the g3x.pc in
# BUILD_DIR (or any folder holding a g3x.pc); with the sanitizers when libg3x.so was built with
# them (the ASan runtime has to come first in the process). Fails if pkg-config does.
g3x_flags() {
  local pcdir=$1 libdir=${2:-$1} flags
  flags=$(PKG_CONFIG_PATH="$pcdir" pkg-config --cflags --libs g3x) || return 1
  if ldd "$libdir/libg3x.so" 2>/dev/null | grep -q libasan; then flags="$flags -fsanitize=address,undefined"; fi
  echo "$flags"
}

# start_xvfb FIRST LAST GEOMETRY: a private X server on the first free display in FIRST..LAST
# (each script has its own range), stopped when the script exits; returns once it answers (up
# to 60 s: a loaded machine, or the sanitizer build beside it, starts it slowly). Sets disp.
start_xvfb() {
  local n
  for n in $(seq "$1" "$2"); do [ -e /tmp/.X11-unix/X$n ] || [ -e /tmp/.X$n-lock ] || { disp=$n; break; }; done
  Xvfb :$disp -screen 0 "$3" -nolisten tcp -noreset >/dev/null 2>&1 &  # -noreset: no window between one client leaving and the next arriving
  _xvfb_pid=$!
  trap 'kill $_xvfb_pid 2>/dev/null; wait $_xvfb_pid 2>/dev/null' EXIT  # gone before the next test picks a display
  for n in $(seq 600); do xdpyinfo -display :$disp >/dev/null 2>&1 && return 0; sleep 0.1; done
  echo "note: Xvfb :$disp did not answer within 60 s" >&2
}

# wait_window NAME [SECONDS]: waits (default 30 s) until a window whose name matches NAME is
# mapped and visible on $DISPLAY, and prints its id; fails if none shows by then.
wait_window() {
  timeout "${2:-30}" xdotool search --sync --onlyvisible --name "$1" 2>/dev/null | head -1
}

# wait_for SECONDS COMMAND...: runs COMMAND every 0.1 s until it succeeds (0) or SECONDS pass (1).
wait_for() {
  local deadline=$((SECONDS + $1)); shift
  until "$@"; do [ $SECONDS -lt $deadline ] || return 1; sleep 0.1; done
}

# wait_exit PID [SECONDS]: waits (default 10 s) for the process to end; 1 if it is still running.
wait_exit() {
  wait_for "${2:-10}" bash -c "! kill -0 $1 2>/dev/null"
}
