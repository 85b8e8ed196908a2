#!/usr/bin/env bash
# The GLUT corpus (samples/glut): every program built twice from its one unedited source, once
# against Debian's freeglut and libGL and once against ffl (include/ffl/compat first on the
# include path). The freeglut build runs in a real window on Xvfb, its first frame read back from
# the window (grab_frame.c, preloaded) and traced by apitrace. Checked, on every pixel, within
# one 8-bit level of the window: ffl's own GLUT build drawn per vertex by the GLSL and by the
# CPU, and the apitrace dump replayed by `ffl render --frame 0` (GLSL 3.30 and CPU). Per
# fragment is drawn too and its largest difference printed (it is not expected to match).
# usage: check_glut_corpus.sh BUILD_DIR [OUT_DIR]
set -uo pipefail
build=$1
out=${2:-$(mktemp -d)}
mkdir -p "$out"
work=$(mktemp -d)
glut=$build/glut
ffl=$build/ffl
command -v apitrace >/dev/null || { echo "check_glut_corpus: apitrace is not installed (./run installs it)"; exit 1; }
# shellcheck source=compat_tests/glut/xvfb.sh
source "$(dirname "$0")/xvfb.sh"
start_xvfb "$work" || exit 1

failures=0 programs=0
diff_line() {  # NAME LABEL REFERENCE TEST MUST_MATCH
  local result status
  result=$("$glut/ffl_image_diff" "$3" "$4" --heatmap "$out/$1.$2.diff.png" 2>&1)
  status=$?
  printf '  %-14s %-24s %s\n' "$1" "$2" "$result"
  if [ "$5" = yes ] && [ "$status" -ne 0 ]; then failures=$((failures + 1)); fi
}
printf '  %-14s %-24s %s\n' program "ffl path" "difference to the freeglut window"
for reference in "$glut"/glut_*_freeglut; do
  name=${reference##*/glut_}
  name=${name%_freeglut}
  programs=$((programs + 1))
  if ! FFL_GRAB_OUT="$out/$name.window.png" LD_PRELOAD="$glut/libffl_grab_frame.so" \
       timeout 60 apitrace trace --output "$work/$name.trace" "$reference" >"$work/$name.trace.log" 2>&1; then
    echo "FAIL $name: the freeglut build did not draw a frame"; cat "$work/$name.trace.log"; failures=$((failures + 1)); continue
  fi
  # --blobs keeps the bytes of pointer arguments (glCallLists' names) in files beside the dump.
  mkdir -p "$out/$name.trace"
  (cd "$out/$name.trace" && apitrace dump --blobs --color=never "$work/$name.trace" >"$name.dump" 2>/dev/null)
  for path in glsl-vertex cpu glsl-fragment; do
    FFL_GLUT_OUT="$out/$name.$path.png" FFL_GLUT_PATH=$path "${reference%_freeglut}_ffl" 2>"$work/$name.$path.log" ||
      { echo "FAIL $name: the ffl build ($path) failed"; cat "$work/$name.$path.log"; failures=$((failures + 1)); continue; }
    diff_line "$name" "ffl GLUT, $path" "$out/$name.window.png" "$out/$name.$path.png" \
      "$([ "$path" = glsl-fragment ] && echo no || echo yes)"
  done
  # apitrace cannot record everything (user arrays read by glArrayElement): it says so while
  # tracing, and then the dump is incomplete and not compared.
  if incomplete=$(grep -m 1 "not supported" "$work/$name.trace.log"); then
    printf '  %-14s %-24s %s\n' "$name" "trace" "not compared: ${incomplete#apitrace: }"
    continue
  fi
  size=$("$glut/ffl_image_diff" --size "$out/$name.window.png")
  for backend in "--dialect 330" "--backend cpu"; do
    label="trace, ${backend#--}"
    png="$out/$name.trace-${backend##* }.png"
    # shellcheck disable=SC2086
    "$ffl" render "$out/$name.trace/$name.dump" --frame 0 --size "$size" $backend --out "$png" 2>"$work/$name.render.log" ||
      { echo "FAIL $name: ffl render of the trace"; cat "$work/$name.render.log"; failures=$((failures + 1)); continue; }
    diff_line "$name" "$label" "$out/$name.window.png" "$png" yes
  done
done
echo "GLUT corpus: $programs programs, $failures failures (images in $out)"
[ "$programs" -ge 1 ] && [ "$failures" -eq 0 ]
