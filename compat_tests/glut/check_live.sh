#!/usr/bin/env bash
# The live libGL on the GLUT corpus, compat_tests/live's programs and Debian's glxgears: each program's
# freeglut build, unmodified, runs in a real window on Xvfb plain (Mesa's fixed function) and
# with libffl_gl.so preloaded, and its second frame is read back from the window (grab_frame.c):
# by then libffl_gl draws each display list's primitives from the buffers it kept in the first.
# Checked, on every pixel, within one 8-bit level of the plain frame: FFL_LIGHTING=per-vertex and
# cpu; identical: off (every call passed on). Per fragment must differ somewhere, which shows
# that ffl drew, but for the programs lit alike at every fragment of a primitive (alike below):
# there per fragment too must be within one level, fog and alpha test done by ffl's shader. FFL_LOG must report that ffl drew every primitive and left none to the driver,
# and compiled nothing after frame 1.
# Where the build has it, the program's build linked with -lffl_gl in place of -lGL (libffl_gl's
# forwarding stubs) runs too, per vertex, with nothing preloaded but the grabber: its executable
# must not need libGL itself, and its frame is held to the same tolerance.
# usage: check_live.sh BUILD_DIR [OUT_DIR]
set -uo pipefail
build=$1
out=${2:-$(mktemp -d)}
mkdir -p "$out"
work=$(mktemp -d)
glut=$build/glut
live=$(realpath "$build/libffl_gl.so")
# shellcheck source=compat_tests/glut/xvfb.sh
source "$(dirname "$0")/xvfb.sh"
start_xvfb "$work" || exit 1
export FFL_GRAB_FRAMES=2

failures=0 programs=0 linked_runs=0
alike=" live_fog_alpha "
fail() { echo "FAIL $*"; failures=$((failures + 1)); }
# FFL_LOG's summary of one run: ffl drew every primitive (none under off), left none to the
# driver, and compiled nothing after the first frame.
check_summary() {
  local what=$1 mode=$2 summary=$3
  if [ "$mode" = off ]; then
    [[ $summary == *" 0 draws "* ]] || fail "$what: with FFL_LIGHTING=off ffl drew: $summary"
    return
  fi
  [[ $summary == *" 0 draws "* || -z $summary ]] && fail "$what: ffl drew nothing: $summary"
  [[ $summary == *" 0 left to the driver"* ]] || fail "$what: draws were left to the driver: $summary"
  [[ $summary == *"(0 after the first frame)"* ]] || fail "$what: programs compiled after frame 1: $summary"
}
printf '  %-18s %-13s %s\n' program FFL_LIGHTING "difference to the plain window"
# One program plain and with libffl_gl under each FFL_LIGHTING: `plain` and `with_ffl` are what
# each run preloads, then the command. 1 if its plain run drew no frame.
check_modes() {
  local name=$1 plain=$2 with_ffl=$3 mode log result status
  shift 3
  FFL_GRAB_OUT="$out/$name.plain.png" LD_PRELOAD="$plain" timeout 60 "$@" >/dev/null 2>"$work/$name.plain.log" ||
    { fail "$name: the plain run did not draw a frame"; cat "$work/$name.plain.log"; return 1; }
  for mode in per-vertex cpu off per-fragment; do
    log="$out/$name.$mode.log"
    if ! FFL_LOG=1 FFL_LIGHTING=$mode FFL_GRAB_OUT="$out/$name.$mode.png" LD_PRELOAD="$with_ffl" timeout 60 "$@" >/dev/null 2>"$log"; then
      fail "$name: the run with libffl_gl ($mode) did not draw a frame"; cat "$log"; continue
    fi
    result=$("$glut/ffl_image_diff" "$out/$name.plain.png" "$out/$name.$mode.png" 2>&1)
    status=$?
    printf '  %-18s %-13s %s\n' "$name" "$mode" "$result"
    case $mode in
      per-fragment)
        if [[ $alike == *" $name "* ]]; then
          [ "$status" -eq 0 ] || fail "$name: per fragment is more than one level from the plain window, where both light alike"
        else
          [ "$status" -ne 0 ] || fail "$name: per fragment draws what Mesa's per-vertex lighting draws (did ffl draw?)"
        fi ;;
      off)
        [[ $result == "max 0 levels"* ]] || fail "$name: with FFL_LIGHTING=off the frame differs" ;;
      *)
        [ "$status" -eq 0 ] || fail "$name: $mode is more than one level from the plain window" ;;
    esac
    check_summary "$name ($mode)" "$mode" "$(grep -m 1 "drawn by ffl" "$log")"
  done
}
# The corpus, and the live libGL's own GLUT programs (compat_tests/live/*.c: textures).
for reference in "$glut"/glut_*_freeglut "$glut"/live_*_freeglut; do
  name=${reference##*/}
  name=${name#glut_}
  name=${name%_freeglut}
  programs=$((programs + 1))
  check_modes "$name" "$glut/libffl_grab_frame.so" "$live $glut/libffl_grab_frame.so" "$reference" || continue
  linked="$glut/glut_${name}_linked"
  [ -x "$linked" ] || continue
  linked_runs=$((linked_runs + 1))
  readelf -d "$linked" | grep -q "NEEDED.*libGL\.so" && fail "$name: the build linked with -lffl_gl needs libGL itself"
  log="$out/$name.linked.log"
  if ! FFL_LOG=1 FFL_LIGHTING=per-vertex FFL_GRAB_OUT="$out/$name.linked.png" LD_PRELOAD="$glut/libffl_grab_frame.so" timeout 60 "$linked" >/dev/null 2>"$log"; then
    fail "$name: the build linked with -lffl_gl did not draw a frame"; cat "$log"; continue
  fi
  result=$("$glut/ffl_image_diff" "$out/$name.plain.png" "$out/$name.linked.png" 2>&1) ||
    fail "$name: the build linked with -lffl_gl is more than one level from the plain window"
  printf '  %-18s %-13s %s\n' "$name" "(linked)" "$result"
  check_summary "$name (linked)" per-vertex "$(grep -m 1 "drawn by ffl" "$log")"
done
# Debian's own glxgears (mesa-utils), Xlib and GLX without GLUT: its gears turn by the clock,
# which libfaketime stops, so that every run draws the same frames; the third is compared, by
# which ffl draws the lists from the buffers it kept. The grabber takes its glXSwapBuffers before
# libffl_gl does.
faketime_lib=/usr/lib/x86_64-linux-gnu/faketime/libfaketime.so.1
if ! command -v glxgears >/dev/null || [ ! -e "$faketime_lib" ]; then
  fail "glxgears: needs glxgears (mesa-utils) and libfaketime (faketime); ./run installs them"
else
  programs=$((programs + 1))
  FFL_GRAB_FRAMES=3 FAKETIME="2026-01-01 00:00:00" FAKETIME_NO_CACHE=1 \
    check_modes glxgears "$faketime_lib $glut/libffl_grab_frame.so" "$faketime_lib $glut/libffl_grab_frame.so $live" glxgears
fi
echo "live libGL: $programs programs ($linked_runs also linked with -lffl_gl), $failures failures (frames and FFL_LOG output in $out)"
[ "$programs" -ge 1 ] && [ "$failures" -eq 0 ]
