#!/usr/bin/env bash
# cli.errors: what `ffl shade` and `ffl webgl` say of bad input (exit 2 and a located message, never a crash),
# each command's --help, and `ffl --version`.   check_errors.sh FFL
set -uo pipefail
ffl=$1
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
failures=0

# expect NAME STATUS PATTERN ARGS...: ffl ARGS exits STATUS and its stderr matches PATTERN.
expect() {
  local name=$1 status=$2 pattern=$3
  shift 3
  "$ffl" "$@" >"$work/out" 2>"$work/err"
  local got=$?
  if [ "$got" -ne "$status" ] || ! grep -Eq -- "$pattern" "$work/err"; then
    echo "FAIL $name: exit $got (want $status), stderr:"; head -c 600 "$work/err"; echo
    failures=$((failures + 1))
  else
    echo "ok   $name: $(head -n 1 "$work/err" | sed "s|$work/||")"
  fi
}

{ printf 'glEnable(GL_LIGHT0);\nglLightfv(GL_LIGHT0, GL_POSITION, '
  head -c 100000 /dev/zero | tr '\0' '{'; echo '1'; } >"$work/braces.glc"
expect "100,000 nested braces" 2 "braces.glc:2:291: error: '\{' arrays nested deeper than 256 levels" shade "$work/braces.glc"

{ printf 'glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, '
  for _ in $(seq 1000); do printf '(GLfloat)'; done; echo '2)'; } >"$work/casts.glc"
expect "1,000 chained casts" 2 "casts.glc:1:2343: error: casts nested deeper than 256 levels" shade "$work/casts.glc"

printf 'glEnable(GL_LIGHTING);\n/* opened\nglEnable(GL_LIGHT0);\n' >"$work/comment.glc"
expect "unterminated comment" 2 "comment.glc:2:1: error: unterminated /\* comment" shade "$work/comment.glc"

mkdir "$work/scripts.glc"
expect "a directory" 2 "scripts.glc: error: is a directory, not a script$" shade "$work/scripts.glc"
expect "a missing file" 2 "missing.glc: error: cannot read it: No such file or directory" shade "$work/missing.glc"
printf 'glBegin(GL_POINTS); glVertex3f(0, 0, 0); glEnd();\nglXSwapBuffers(dpy = 0x55d4c1e2a2a0, drawable = 79691778)\nglBegin(GL_POINTS); glVertex3f(1, 0, 0); glEnd();\n' >"$work/frames.glc"
expect "a frame past the last" 2 "frames.glc has 2 frames \\(0-1\\); frame 2 does not exist" render "$work/frames.glc" --frame 2 --out "$work/x.png"
expect "a malformed --frames" 2 "^ffl: --frames takes A-B or N" shade "$work/frames.glc" --frames 1-0
expect "--frame with a range" 2 "^ffl: --frame takes one frame number N" compare "$work/frames.glc" --frame 0-1
expect "an unknown command" 2 "^ffl: unknown command 'shades'" shades x
expect "webgl without --out" 2 "^ffl: webgl needs --out DIR" webgl "$work/frames.glc"
expect "webgl without its module" 2 "needs ffl's WebAssembly module, and .*missing.js cannot be read: build it with ./run web" \
  webgl "$work/frames.glc" --out "$work/page" --module "$work/missing.js"
expect "webgl of a bad script" 2 "comment.glc:2:1: error: unterminated" webgl "$work/comment.glc" --out "$work/page"
expect "webgl's --width" 2 "^ffl: --width takes pixels in \[1, 4096\]" webgl "$work/frames.glc" --out "$work/page" --width 0

for command in shade render compare glsl explain report stability webgl; do
  if ! "$ffl" "$command" --help >"$work/help" 2>&1 || ! head -n 1 "$work/help" | grep -q "^usage: ffl $command"; then
    echo "FAIL $command --help:"; head -n 3 "$work/help"; failures=$((failures + 1))
  fi
done
echo "ok   each command's --help: its own usage"

if "$ffl" --version >"$work/version" 2>&1 && grep -Eq '^ffl [0-9]+\.[0-9]+\.[0-9]+$' "$work/version" &&
   grep -Eq '^OSMesa: .*Mesa [0-9]+\.[0-9]+' "$work/version"; then
  echo "ok   --version: $(tr '\n' ' ' <"$work/version")"
else
  echo "FAIL --version:"; cat "$work/version"; failures=$((failures + 1))
fi
[ "$failures" -eq 0 ]
