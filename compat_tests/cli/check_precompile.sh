#!/usr/bin/env bash
# `ffl glsl SCRIPT --precompile`: the programs a script's draws use, built and written ahead.
# usage: check_precompile.sh FFL SCRIPTS_DIR WORK_DIR
set -euo pipefail
ffl=$1 scripts=$2 work=$3
rm -rf "$work" && mkdir -p "$work"
fail() { echo "FAIL: $*"; exit 1; }
scene=$scripts/color_material.glc

# Four keys, each program built, and together they light every vertex the script draws.
out=$("$ffl" glsl "$scene" --precompile --out "$work/330")
echo "$out"
grep -q '^4 programs (per-vertex, GLSL 3.30) light the script' <<<"$out" || fail "not 4 programs"
vertices=$("$ffl" shade "$scene" | tail -n +2 | wc -l)
grep -q "light the script's $vertices vertices" <<<"$out" || fail "the programs do not light the script's $vertices vertices"
rows=$(grep -Ec '^ +[0-9]+ +[0-9]+ +[0-9]+\.[0-9] +[0-9]+\.[0-9]  [a-z]' <<<"$out")
[ "$rows" -eq 4 ] || fail "$rows timed rows, not 4"
sum=$(grep -E '^ +[0-9]+ +[0-9]+ +[0-9]' <<<"$out" | awk '{ s += $2 } END { print s }')
[ "$sum" -eq "$vertices" ] || fail "the rows' vertices add up to $sum, not $vertices"

# What it writes: four programs, the first the one `ffl glsl` prints for the first draw.
[ "$(wc -l < "$work/330/programs.txt")" -eq 4 ] || fail "programs.txt has not 4 lines"
for i in 1 2 3 4; do [ -s "$work/330/program$i.vert" ] && [ -s "$work/330/program$i.frag" ] || fail "program$i missing"; done
"$ffl" glsl "$scene" | sed -n '/^\/\/ ---- vertex shader$/,/^\/\/ ---- fragment shader$/p' | sed '1d;$d' > "$work/first.vert"
cmp -s "$work/first.vert" "$work/330/program1.vert" || fail "program1.vert is not the first draw's vertex shader"
! cmp -s "$work/330/program1.vert" "$work/330/program2.vert" || fail "programs 1 and 2 are the same"

# ES 3.00: generated, not compiled here, and valid by glslang.
out=$("$ffl" glsl "$scene" --precompile --dialect es300 --out "$work/es")
grep -q 'generated only' <<<"$out" || fail "ES 3.00 was not reported as generated only"
for f in "$work"/es/program*.vert "$work"/es/program*.frag; do glslangValidator "$f" >/dev/null || fail "glslang rejects $f"; done

# The uber program is one program for every key; per fragment, GLSL 1.20 builds too.
"$ffl" glsl "$scene" --precompile --uber | grep -q '^1 program (per-vertex, GLSL 3.30, uber)' || fail "uber: not one program"
"$ffl" glsl "$scene" --precompile --mode per-fragment --dialect 120 | grep -q '^4 programs (per-fragment, GLSL 1.20)' ||
  fail "per fragment in GLSL 1.20: not 4 programs"

# Bad usage.
set +e
"$ffl" glsl "$scene" --out "$work/x" 2>/dev/null; [ $? -eq 2 ] || fail "--out without --precompile is not bad usage"
"$ffl" glsl "$work/none.glc" --precompile 2>/dev/null; [ $? -eq 2 ] || fail "a missing script is not bad input"
echo "precompile: all checks passed"
