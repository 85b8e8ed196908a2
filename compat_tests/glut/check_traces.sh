#!/usr/bin/env bash
# The live libGL under apitrace's replayer: each GLUT program's freeglut build, unmodified, is
# traced (apitrace trace) in a real window on Xvfb for FRAMES frames. glretrace then replays the
# trace plain (Mesa's fixed function) and with libffl_gl.so preloaded per vertex, and every frame
# of the two replays is compared: within one 8-bit level on every pixel. FFL_LOG must report that
# ffl drew every primitive of the replay and compiled nothing after frame 1.
#
# A replay's first frame is left out: glretrace creates its window at 32x32 and resizes it at the
# trace's first glViewport, and Mesa's software rasteriser takes the new size only at the next
# swap, so the first frame draws into a 32x32 corner of a buffer whose other pixels are undefined.
# From the second frame on the plain replay must match the program's own window (checked too), so
# the reference is Mesa's picture and not an artefact of the replay. One exception, found in the
# trace itself: apitrace records client-array data only at glDrawArrays and glDrawElements, not at
# glArrayElement, so a trace that calls glArrayElement on client arrays replays other vertices
# there; its replay is still compared with libffl_gl's, but not with the window.
# usage: check_traces.sh BUILD_DIR [OUT_DIR] [FRAMES]
set -uo pipefail
build=$1
out=${2:-$(mktemp -d)}
frames=${3:-3}
mkdir -p "$out"
work=$(mktemp -d)
glut=$build/glut
live=$(realpath "$build/libffl_gl.so")
command -v apitrace >/dev/null && command -v glretrace >/dev/null ||
  { echo "apitrace and glretrace are not installed (./run installs them)"; exit 1; }
# shellcheck source=compat_tests/glut/xvfb.sh
source "$(dirname "$0")/xvfb.sh"
start_xvfb "$work" || exit 1

failures=0 programs=0 compared=0
fail() { echo "FAIL $*"; failures=$((failures + 1)); }
printf '  %-14s %-7s %-46s %s\n' program frame "plain replay against libffl_gl's" "plain replay against the window"
for reference in "$glut"/glut_*_freeglut; do
  name=${reference##*/glut_}
  name=${name%_freeglut}
  programs=$((programs + 1))
  rm -rf "${out:?}/$name" && mkdir -p "$out/$name/window"
  # The window's frames are numbered as the grabber writes them: one file per swap, overwritten,
  # so the last frame is what is kept; that is the one the replays' last snapshot is held to.
  if ! FFL_GRAB_FRAMES=$frames FFL_GRAB_OUT="$out/$name/window.png" LD_PRELOAD="$glut/libffl_grab_frame.so" \
       timeout 60 apitrace trace --output "$out/$name/$name.trace" "$reference" >/dev/null 2>"$work/$name.trace.log"; then
    fail "$name: the traced run did not draw $frames frames"; cat "$work/$name.trace.log"; continue
  fi
  timeout 60 glretrace -s "$out/$name/plain-" "$out/$name/$name.trace" >/dev/null 2>"$work/$name.plain.log" ||
    { fail "$name: the plain replay failed"; cat "$work/$name.plain.log"; continue; }
  log="$out/$name/ffl.log"
  FFL_LOG=1 FFL_LIGHTING=per-vertex LD_PRELOAD="$live" timeout 60 glretrace -s "$out/$name/ffl-" "$out/$name/$name.trace" >/dev/null 2>"$log" ||
    { fail "$name: the replay with libffl_gl failed"; cat "$log"; continue; }
  array_elements=$(apitrace dump --color=never "$out/$name/$name.trace" 2>/dev/null | grep -c " glArrayElement(")
  mapfile -t plain < <(ls "$out/$name"/plain-*.png 2>/dev/null)
  [ "${#plain[@]}" -eq "$frames" ] || { fail "$name: the plain replay wrote ${#plain[@]} of $frames frames"; continue; }
  for ((i = 1; i < frames; i++)); do
    frame=${plain[i]##*/plain-}
    theirs="$out/$name/ffl-$frame"
    [ -f "$theirs" ] || { fail "$name: the replay with libffl_gl has no frame ${frame%.png}"; continue; }
    result=$("$glut/ffl_image_diff" "${plain[i]}" "$theirs" 2>&1)
    status=$?
    window="(not the last frame)"
    if ((i == frames - 1)) && ((array_elements > 0)); then
      window="(not compared: $array_elements glArrayElement calls, whose arrays apitrace does not record)"
    elif ((i == frames - 1)); then
      window=$("$glut/ffl_image_diff" "$out/$name/window.png" "${plain[i]}" 2>&1) ||
        fail "$name: the plain replay's last frame is more than one level from the program's window"
    fi
    printf '  %-14s %-7s %-46s %s\n' "$name" "$((i + 1))" "$result" "$window"
    compared=$((compared + 1))
    [ "$status" -eq 0 ] || fail "$name: frame $((i + 1)) of the replay with libffl_gl is more than one level from the plain replay's"
  done
  summary=$(grep -m 1 "drawn by ffl" "$log")
  [[ $summary == *" 0 draws "* || -z $summary ]] && fail "$name: ffl drew nothing in the replay: $summary"
  [[ $summary == *" 0 left to the driver"* ]] || fail "$name: draws of the replay were left to the driver: $summary"
  [[ $summary == *"(0 after the first frame)"* ]] || fail "$name: programs compiled after frame 1 of the replay: $summary"
done
echo "live libGL under glretrace: $programs programs, $compared frames compared, $failures failures (traces, frames and FFL_LOG output in $out)"
[ "$programs" -ge 1 ] && [ "$compared" -ge 1 ] && [ "$failures" -eq 0 ]
