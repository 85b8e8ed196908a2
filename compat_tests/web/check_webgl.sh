#!/usr/bin/env bash
# ffl in the browser: each bundled scene (samples/scripts) written as a page by `ffl webgl` and
# drawn by headless Chromium, whose WebGL2 runs ffl's GLSL ES 3.00 through ANGLE's translator
# on SwiftShader: a second compiler and rasteriser beside llvmpipe. The frame comes back in the
# page's <img id="ffl-frame"> (--dump-dom). Checked on every pixel: per vertex within one 8-bit
# level of OSMesa's fixed function, per fragment within one level of ffl's own per-fragment
# program in llvmpipe (an EGL core context, which draws quads as the page does). A scene the
# page says it cannot draw as GL does (polygon modes, wide points) is listed with its reason.
# Then every program of ffl's shader sweep through ANGLE, and two pages that must fail.
# usage: check_webgl.sh BUILD_DIR WEB_MODULE [OUT_DIR]
set -uo pipefail
build=$1
module=$2
out=${3:-$(mktemp -d)}
mkdir -p "$out"
ffl=$build/ffl
diff=$build/glut/ffl_image_diff
here=$(cd "$(dirname "$0")" && pwd)
scripts=$(cd "$here/../../samples/scripts" && pwd)
command -v chromium >/dev/null || { echo "check_webgl: chromium is not installed (./run installs it)"; exit 1; }
command -v node >/dev/null || { echo "check_webgl: node is not installed (./run installs it with emscripten)"; exit 1; }
[ -r "$module" ] || { echo "check_webgl: no WebAssembly module at $module (./run web builds it)"; exit 1; }
size=128

# PAGE_DIR -> PAGE_DIR/frame.png; prints the page's title (ffl-ready, or ffl-error: ...). The
# page is read once it says it is done (dump_page.js, over the DevTools protocol): --dump-dom's
# virtual clock jumps ahead while the page waits on its module's compile, and could dump it early.
draw_in_chromium() {
  timeout 400 node "$here/dump_page.js" "$1" 300 >"$1/dom.html" 2>"$1/chromium.log"
  python3 - "$1" <<'PY'
import base64, html, re, sys
d = open(sys.argv[1] + "/dom.html", encoding="utf-8").read()
title = re.search(r"<title>(.*?)</title>", d, re.S)
print(html.unescape(title.group(1)) if title else "no title (the page did not load)")
frame = re.search(r'<img id="ffl-frame"[^>]*src="data:image/png;base64,([^"]+)"', d)
if frame: open(sys.argv[1] + "/frame.png", "wb").write(base64.b64decode(frame.group(1)))
notes = re.search(r'<pre id="ffl-notes">(.*?)</pre>', d, re.S)
open(sys.argv[1] + "/notes.txt", "w").write(html.unescape(notes.group(1)) if notes else "")
vertices = re.search(r'<pre id="ffl-vertices" hidden="">(.*?)</pre>', d, re.S)
open(sys.argv[1] + "/vertices.csv", "w").write(html.unescape(vertices.group(1)) if vertices else "")
renderer = re.search(r'<pre id="ffl-renderer">(.*?)</pre>', d, re.S)
open(sys.argv[1] + "/renderer.txt", "w").write(html.unescape(renderer.group(1)) if renderer else "")
PY
}

# PAGE_DIR SCRIPT: the page's per-vertex colours (transform feedback) against `ffl shade` (the
# float CPU reference, every glVertex in order), front and back primary. Prints the largest
# difference; fails past 1e-5, the bound the llvmpipe programs meet against long double.
compare_vertices() {
  "$ffl" shade "$2" >"$1/reference.csv" 2>/dev/null
  python3 - "$1" <<'PY'
import math, sys
page = [l.split(",") for l in open(sys.argv[1] + "/vertices.csv").read().split("\n") if l.strip()]
ref = [l.split(",") for l in open(sys.argv[1] + "/reference.csv").read().split("\n")[1:] if l.strip()]
if len(page) != len(ref):
    print("vertices: %d from the page, %d from ffl shade" % (len(page), len(ref))); sys.exit(1)
worst = 0.0
for p, r in zip(page, ref):
    for k in range(8):
        a, b = float(p[k]), float(r[1 + k])
        d = 0.0 if (math.isnan(a) and math.isnan(b)) else abs(a - b)
        worst = max(worst, d if not math.isnan(d) else math.inf)
print("%d vertices, largest difference %.3g" % (len(page), worst))
sys.exit(0 if worst <= 1e-5 else 1)
PY
}

# LABEL MODE REFERENCE PAGE_DIR: the page's frame against the reference, off edges (a failure
# unless the page named something WebGL2 cannot draw as GL does).
judge() {
  local result status unsupported
  result=$("$diff" "$3" "$4/frame.png" --edges --heatmap "$4/diff.png" 2>&1)
  status=$?
  unsupported=$(grep -h "WebGL2" "$4/notes.txt" | paste -sd ';' -)
  if [ -n "$unsupported" ]; then
    printf '  %-28s %-13s %s (not required: %s)\n' "$1" "$2" "$result" "$unsupported"
  else
    printf '  %-28s %-13s %s\n' "$1" "$2" "$result"
    [ $status -eq 0 ] || failures=$((failures + 1))
  fi
}

failures=0 scenes=0
printf '  %-28s %-13s %s\n' scene mode "difference (SwiftShader page against its reference)"
for script in "${FFL_WEBGL_SCENES:-$scripts}"/*.glc; do
  name=$(basename "$script" .glc)
  scenes=$((scenes + 1))
  for mode in per-vertex per-fragment; do
    page="$out/$name.$mode"
    rm -rf "$page"
    if ! "$ffl" webgl "$script" --out "$page" --width $size --height $size --mode $mode --module "$module" >/dev/null 2>"$out/$name.$mode.log"; then
      echo "FAIL $name $mode: ffl webgl"; cat "$out/$name.$mode.log"; failures=$((failures + 1)); continue
    fi
    title=$(draw_in_chromium "$page")
    if [ "$title" != ffl-ready ] || [ ! -s "$page/frame.png" ]; then
      echo "FAIL $name $mode: the page did not draw ($title)"; tail -n 5 "$page/chromium.log"; failures=$((failures + 1)); continue
    fi
    if [ $mode = per-vertex ]; then
      vertices=$(compare_vertices "$page" "$script") || { echo "FAIL $name: per-vertex colours: $vertices"; failures=$((failures + 1)); }
      printf '  %-28s %-13s %s\n' "$name" "vertices" "$vertices (SwiftShader's per-vertex outputs against ffl shade)"
      "$ffl" render "$script" --backend osmesa --size ${size}x$size --out "$page/reference.png" >/dev/null 2>&1
    else
      "$ffl" render "$script" --mode per-fragment --context egl --dialect 330 --size ${size}x$size --out "$page/reference.png" >/dev/null 2>&1
    fi
    judge "$name" $mode "$page/reference.png" "$page"
  done
done
# The GLUT corpus's frames: each program's apitrace dump (frame 0, its blob files inside the
# page) against its freeglut window on Mesa (per vertex) and against ffl's per-fragment program in
# llvmpipe, as the corpus test (glut.corpus, run first) left them in build/glut/corpus. Dumps that
# the corpus test could not compare (apitrace reports them incomplete) have no trace image there.
corpus=$build/glut/corpus
programs=0
for dump in "$corpus"/*.trace/*.dump; do
  [ -f "$dump" ] || continue
  name=$(basename "$dump" .dump)
  [ -f "$corpus/$name.trace-330.png" ] || { printf '  %-28s %-13s %s\n' "$name (GLUT)" "" "not compared: the corpus test could not compare its dump"; continue; }
  size=$("$diff" --size "$corpus/$name.window.png")
  compared=no
  for mode in per-vertex per-fragment; do
    page="$out/glut_$name.$mode"
    rm -rf "$page"
    if ! "$ffl" webgl "$dump" --frame 0 --width "${size%x*}" --height "${size#*x}" --mode $mode --module "$module" --out "$page" >/dev/null 2>"$page.log"; then
      if grep -q "more than a page can carry" "$page.log"; then  # freeglut's wire shapes: one blob per array draw
        printf '  %-28s %-13s %s\n' "$name (GLUT)" "$mode" "not compared: $(grep -o "the dump's blob files.*" "$page.log")"
        continue
      fi
      echo "FAIL $name (GLUT) $mode: ffl webgl"; tail -n 3 "$page.log"; failures=$((failures + 1)); continue
    fi
    title=$(draw_in_chromium "$page")
    if [ "$title" != ffl-ready ] || [ ! -s "$page/frame.png" ]; then
      echo "FAIL $name (GLUT) $mode: the page did not draw ($title)"; failures=$((failures + 1)); continue
    fi
    if [ $mode = per-vertex ]; then
      reference="$corpus/$name.window.png"
    else
      reference="$page/reference.png"
      "$ffl" render "$dump" --frame 0 --mode per-fragment --context egl --dialect 330 --size "$size" --out "$reference" >/dev/null 2>&1
    fi
    judge "$name (GLUT)" $mode "$reference" "$page"
    compared=yes
  done
  [ $compared = no ] || programs=$((programs + 1))
done
[ $programs -gt 0 ] || echo "  (no GLUT corpus frames in $corpus: glut.corpus writes them)"

# The shader sweep (glsl_sweep_programs, ES 3.00, both modes) through ANGLE's translator: every
# program compiled and linked in the page.
page="$out/sweep"
rm -rf "$page"
"$ffl" webgl "$scripts/apitrace_dump.glc" --sweep --out "$page" --module "$module" >/dev/null 2>&1
title=$(draw_in_chromium "$page")
swept=$(python3 -c 'import html, re, sys; m = re.search(r"<pre id=\"ffl-sweep\">(.*?)</pre>", open(sys.argv[1]).read(), re.S); print(html.unescape(m.group(1)) if m else "")' "$page/dom.html")
if [ "$title" = ffl-ready ] && [[ "$swept" == *" programs compiled and linked, 0 failures" ]]; then
  printf '  %-28s %-13s %s\n' "shader sweep" "ES 3.00" "$swept (ANGLE's translator)"
else
  echo "FAIL shader sweep: $title: $swept"; failures=$((failures + 1))
fi

# Pages that cannot draw say why, in the page and its title: a script past the vertex budget,
# and one whose replay fails (an array of one value where glLightfv needs four).
bad="$out/bad"
mkdir -p "$bad"
printf 'glEnable(GL_LIGHTING);\nglLightfv(GL_LIGHT0, GL_POSITION, {1});\nglBegin(GL_POINTS); glVertex3f(0, 0, 0); glEnd();\n' >"$bad/short_array.glc"
for case in "budget:$scripts/directional_sphere.glc:--max-vertices 10:more than this page draws" \
            "replay:$bad/short_array.glc::glLightfv"; do
  IFS=: read -r label script options expected <<<"$case"
  page="$bad/$label"
  # shellcheck disable=SC2086
  "$ffl" webgl "$script" --out "$page" --width 32 --height 32 $options --module "$module" >/dev/null 2>&1
  title=$(draw_in_chromium "$page")
  message=$(grep -o '<p id="ffl-message">[^<]*' "$page/dom.html" | sed 's/.*>//')
  if [[ "$title" == ffl-error:*"$expected"* && -n "$message" ]]; then
    printf '  %-28s %-13s %s\n' "bad input" "$label" "$title"
  else
    echo "FAIL bad input $label: title \"$title\", message \"$message\""; failures=$((failures + 1))
  fi
done

echo "  renderer: $(cat "$out"/apitrace_dump.per-vertex/renderer.txt 2>/dev/null)"
echo "WebGL2 in headless Chromium: $scenes scenes and $programs GLUT programs, 2 modes, $failures failures (pages and frames in $out)"
[ $failures -eq 0 ]
