# Sourced by the window tests: start_xvfb WORK_DIR starts Xvfb on a display number it picks itself
# (-displayfd), exports DISPLAY, and stops it by its own pid when the calling script exits.
start_xvfb() {
  local work=$1
  command -v Xvfb >/dev/null || { echo "Xvfb is not installed (./run installs it)"; return 1; }
  Xvfb -displayfd 3 -screen 0 640x480x24 -nolisten tcp 3>"$work/display" 2>"$work/xvfb.log" &
  xvfb_pid=$!
  trap 'kill "$xvfb_pid" 2>/dev/null; wait "$xvfb_pid" 2>/dev/null; rm -rf "'"$work"'"' EXIT
  for _ in $(seq 100); do [ -s "$work/display" ] && break; sleep 0.1; done
  [ -s "$work/display" ] || { echo "Xvfb did not start:"; cat "$work/xvfb.log"; return 1; }
  export DISPLAY=:$(cat "$work/display")
}
