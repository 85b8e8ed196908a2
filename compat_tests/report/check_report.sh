#!/usr/bin/env bash
# The report page in headless Chromium: it loads, and every image on it is present and decodes.
# The page counts its own decoded images into its title; --dump-dom prints the DOM after load.
# usage: check_report.sh BUILD_DIR SOURCE_DIR
set -euo pipefail
build=$1 source=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
browser=$(command -v chromium || command -v chromium-browser || true)
[ -n "$browser" ] || { echo "chromium not found (Debian package chromium)"; exit 1; }
mkdir -p "$work/samples"
for osmesa in "$build"/samples/sample_*_osmesa; do
  "$osmesa" "$work/samples" >/dev/null
  "${osmesa%_osmesa}_ffl" "$work/samples" >/dev/null
done
"$build/ffl" report --out "$work" --scripts "$source/samples/scripts" --samples "$work/samples" --size 128 >/dev/null 2>&1
dom=$("$browser" --headless --no-sandbox --disable-gpu --virtual-time-budget=10000 --dump-dom "file://$work/report.html" 2>/dev/null)
title=$(printf '%s' "$dom" | grep -o 'ffl report: [0-9]* of [0-9]* images decoded' || true)
echo "${title:-no title: the page did not load or its check did not run}"
[ -n "$title" ] || exit 1
[[ $title =~ ffl\ report:\ ([0-9]+)\ of\ ([0-9]+) ]]
decoded=${BASH_REMATCH[1]} total=${BASH_REMATCH[2]}
images=$(printf '%s' "$dom" | grep -o '<img ' | wc -l)
echo "img elements in the page: $images"
[ "$total" -gt 0 ] && [ "$decoded" -eq "$total" ] && [ "$images" -eq "$total" ]
