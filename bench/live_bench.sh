#!/usr/bin/env bash
# The live libGL's frame rate: a gears-like program (samples/glut/gears.c) and 24 teapots of 24
# materials (bench/glut/teapots.c), unmodified freeglut builds in the same window on Xvfb, and
# Debian's own glxgears (its clock stopped by libfaketime, so that every frame draws the same
# gears; the grabber's clock is left running), timed plain (Mesa's fixed function) and with
# libffl_gl.so preloaded per vertex and per fragment.
#
# Each run draws FRAMES frames and the frame grabber (FFL_GRAB_CLOCK) times those after the first,
# whose compiles are counted apart (FFL_LOG). The runs go in rounds, the order of the modes reversed
# every other round so that a busy spell on a shared machine does not always hit the same one; each
# row keeps its best round, and its ratio to plain is also given as the median over the rounds of
# the ratio within each round, which a single fast or slow run moves least. The target is judged
# on that median. Before timing, each mode's first frame is held to the plain window's
# (within one 8-bit level per vertex), so that the rates are of the right picture.
#
# Prints one table and writes OUT_DIR/live_bench.csv. CPU time is the process's (the program,
# libffl_gl, and llvmpipe's threads); "added" is its per-frame difference to the plain run.
# usage: live_bench.sh BUILD_DIR [OUT_DIR]   (environment: FFL_LIVE_BENCH_ROUNDS, default 3)
set -uo pipefail
build=$1
out=${2:-out}
rounds=${FFL_LIVE_BENCH_ROUNDS:-3}
glut=$build/glut
live=$(realpath "$build/libffl_gl.so")
mkdir -p "$out/live_bench"
work=$(mktemp -d)
# shellcheck source=compat_tests/glut/xvfb.sh
source "$(dirname "$0")/../compat_tests/glut/xvfb.sh"
start_xvfb "$work" || exit 1

faketime_lib=/usr/lib/x86_64-linux-gnu/faketime/libfaketime.so.1
programs=("gears:$glut/glut_gears_freeglut:2000" "teapots:$glut/bench_teapots_freeglut:40" "glxgears:$(command -v glxgears):2000")
modes=(plain per-vertex per-fragment)
for entry in "${programs[@]}"; do
  binary=${entry#*:}; binary=${binary%:*}
  [ -x "$binary" ] || { echo "live_bench: ${entry%%:*} is not there (configure with the GLUT corpus and libffl_gl; ./run installs glxgears)"; exit 2; }
done
[ -e "$faketime_lib" ] || { echo "live_bench: needs libfaketime (./run installs faketime)"; exit 2; }

# What a run of program $1 in mode $2 preloads: the grabber, and libffl_gl but plain; glxgears,
# which swaps by glXSwapBuffers, takes the grabber before libffl_gl, behind its stopped clock.
preload_for() {
  if [ "$1" = glxgears ]; then
    [ "$2" = plain ] && echo "$faketime_lib $glut/libffl_grab_frame.so" || echo "$faketime_lib $glut/libffl_grab_frame.so $live"
  else
    [ "$2" = plain ] && echo "$glut/libffl_grab_frame.so" || echo "$live $glut/libffl_grab_frame.so"
  fi
}
export FAKETIME="2026-01-01 00:00:00" FAKETIME_NO_CACHE=1 FAKETIME_DONT_FAKE_MONOTONIC=1  # read by libfaketime alone

failures=0
declare -A best_fps best_cpu after_first round_fps
echo "live_bench: checking each mode's first frame against the plain window"
for entry in "${programs[@]}"; do
  name=${entry%%:*}; binary=${entry#*:}; binary=${binary%:*}
  for mode in "${modes[@]}"; do
    FFL_LIGHTING=$mode FFL_GRAB_OUT="$out/live_bench/$name.$mode.png" LD_PRELOAD="$(preload_for "$name" "$mode")" \
      timeout 120 "$binary" >/dev/null 2>"$work/check.log" || { echo "live_bench: $name ($mode) did not draw"; cat "$work/check.log"; exit 1; }
  done
  result=$("$glut/ffl_image_diff" "$out/live_bench/$name.plain.png" "$out/live_bench/$name.per-vertex.png" 2>&1) ||
    { echo "live_bench: FAIL $name: per vertex is more than one level from the plain window: $result"; failures=$((failures + 1)); }
  echo "  $name, per vertex against plain: $result"
done

for ((round = 1; round <= rounds; round++)); do
  order=("${modes[@]}")
  ((round % 2 == 0)) && order=(per-fragment per-vertex plain)
  echo "live_bench: round $round of $rounds (${order[*]})"
  for entry in "${programs[@]}"; do
    name=${entry%%:*}; frames=${entry##*:}; binary=${entry#*:}; binary=${binary%:*}
    for mode in "${order[@]}"; do
      log="$work/$name.$mode.log"
      FFL_LOG=1 FFL_LIGHTING=$mode FFL_GRAB_FRAMES=$((frames + 1)) FFL_GRAB_CLOCK=1 LD_PRELOAD="$(preload_for "$name" "$mode")" \
        timeout 300 "$binary" >/dev/null 2>"$log" || { echo "live_bench: $name ($mode) failed"; cat "$log"; exit 1; }
      read -r n wall cpu < <(sed -n 's/^grab_frame: \([0-9]*\) frames after the first: \([0-9.]*\) s wall, \([0-9.]*\) s cpu$/\1 \2 \3/p' "$log")
      [ -n "${n:-}" ] || { echo "live_bench: $name ($mode) printed no timing"; cat "$log"; exit 1; }
      fps=$(awk -v n="$n" -v w="$wall" 'BEGIN { printf "%.1f", n / w }')
      cpu_ms=$(awk -v n="$n" -v c="$cpu" 'BEGIN { printf "%.3f", 1000 * c / n }')
      key=$name.$mode
      round_fps[$key.$round]=$fps
      if [ -z "${best_fps[$key]:-}" ] || awk -v a="$fps" -v b="${best_fps[$key]}" 'BEGIN { exit !(a > b) }'; then
        best_fps[$key]=$fps best_cpu[$key]=$cpu_ms
      fi
      if [ "$mode" = plain ]; then after_first[$key]="-"
      else after_first[$key]=$(sed -n 's/.*programs compiled (\([0-9]*\) after the first frame).*/\1/p' "$log"); fi
      printf '    %-8s %-13s %8s frames/s\n' "$name" "$mode" "$fps"
    done
  done
done

# The median over the rounds of the mode's frame rate over plain's in the same round.
paired_median() {
  local name=$1 mode=$2 r
  for ((r = 1; r <= rounds; r++)); do
    awk -v a="${round_fps[$name.$mode.$r]}" -v b="${round_fps[$name.plain.$r]}" 'BEGIN { printf "%.6f\n", a / b }'
  done | sort -g | awk '{ v[NR] = $1 } END { printf "%.3f", NR % 2 ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2 }'
}

csv="$out/live_bench.csv"
echo "program,mode,frames_per_s,ratio_to_plain,median_ratio_to_plain,cpu_ms_per_frame,cpu_ms_added_per_frame,programs_after_first_frame" >"$csv"
printf '\n%-8s %-13s %10s %9s %15s %14s %14s %s\n' program mode frames/s "x plain" "x plain, median" "CPU ms/frame" "added ms" \
  "compiles after frame 1"
declare -A median_ratio
for entry in "${programs[@]}"; do
  name=${entry%%:*}
  for mode in "${modes[@]}"; do
    key=$name.$mode
    ratio=$(awk -v a="${best_fps[$key]}" -v b="${best_fps[$name.plain]}" 'BEGIN { printf "%.2f", a / b }')
    median_ratio[$key]=$(paired_median "$name" "$mode")
    added=$(awk -v a="${best_cpu[$key]}" -v b="${best_cpu[$name.plain]}" 'BEGIN { printf "%.3f", a - b }')
    printf '%-8s %-13s %10s %8sx %14sx %14s %14s %s\n' "$name" "$mode" "${best_fps[$key]}" "$ratio" "${median_ratio[$key]}" \
      "${best_cpu[$key]}" "$added" "${after_first[$key]}"
    echo "$name,$mode,${best_fps[$key]},$ratio,${median_ratio[$key]},${best_cpu[$key]},$added,${after_first[$key]}" >>"$csv"
    [ "$mode" = plain ] || [ "${after_first[$key]}" = 0 ] || { echo "live_bench: FAIL $name ($mode) compiled programs after frame 1"; failures=$((failures + 1)); }
  done
done
echo "target: per vertex at 1.0x plain or more on each program (the median ratio); 0 compiles after frame 1"
for entry in "${programs[@]}"; do
  name=${entry%%:*}
  awk -v a="${median_ratio[$name.per-vertex]}" 'BEGIN { exit !(a >= 1.0) }' &&
    echo "  $name: met (median ${median_ratio[$name.per-vertex]}x)" || echo "  $name: not met (median ${median_ratio[$name.per-vertex]}x)"
done
echo "live_bench: wrote $csv"
[ "$failures" -eq 0 ]
