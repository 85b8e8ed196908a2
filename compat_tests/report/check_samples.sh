#!/usr/bin/env bash
# Every sample program, built against OSMesa's GL and against ffl's drop-in header from the same
# source, draws the same picture: ffl's CPU and GLSL per-vertex paths within one 8-bit level of
# OSMesa at every pixel (ffl report exits 1 otherwise). usage: check_samples.sh BUILD_DIR
set -euo pipefail
build=$1
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
mkdir -p "$work/samples" "$work/no_scripts"
for osmesa in "$build"/samples/sample_*_osmesa; do
  "$osmesa" "$work/samples" >/dev/null
  "${osmesa%_osmesa}_ffl" "$work/samples" >/dev/null
done
count=$(ls "$work/samples"/*.osmesa.png | wc -l)
echo "samples: $count"
[ "$count" -ge 6 ]
"$build/ffl" report --out "$work/report" --scripts "$work/no_scripts" --samples "$work/samples" 2>/dev/null
