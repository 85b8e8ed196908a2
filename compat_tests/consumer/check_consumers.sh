#!/usr/bin/env bash
# Builds and runs the README's three examples against an installed ffl, as a user would:
#   check_consumers.sh SOURCE_DIR PREFIX WORK_DIR
# the C++ one through an out-of-tree CMake project (find_package(ffl) only), the C one with cc and
# pkg-config --static ffl_draw and through the same CMake project (ffl::draw), the call script with PREFIX/bin/ffl. The three must light the
# vertex alike (1e-6) and as OSMesa does (1e-4); the installed .pc files must name PREFIX. Then a
# GLUT program (samples/glut/gears.c) builds unedited against the installed compat headers and draws.
set -euo pipefail
src=$(realpath "$1") prefix=$(realpath -m "$2") work=$(realpath -m "$3")
rm -rf "$work" && mkdir -p "$work"
fail() { echo "consumer: $*" >&2; exit 1; }

# The fenced block after "<!-- example: NAME -->" in the README.
example() {
  awk -v name="$1" '$0 == "<!-- example: " name " -->" { want = 1; next }
                    want && /^```/ { if (inside) exit; inside = 1; next }
                    inside { print }' "$src/README.md"
}
example cpp >"$work/main.cpp"
example c >"$work/app.c"
example glc >"$work/lit.glc"
for f in main.cpp app.c lit.glc; do [ -s "$work/$f" ] || fail "README has no example for $f"; done

export PKG_CONFIG_PATH="$prefix/lib/pkgconfig:$prefix/lib/$(gcc -print-multiarch)/pkgconfig${PKG_CONFIG_PATH:+:$PKG_CONFIG_PATH}"
[ "$(pkg-config --variable=prefix ffl)" = "$prefix" ] || fail "ffl.pc says prefix=$(pkg-config --variable=prefix ffl), not $prefix"

echo "==> C++ and C: find_package(ffl) against $prefix"
mkdir "$work/cpp" && cp "$src/compat_tests/consumer/CMakeLists.txt" "$work/main.cpp" "$work/app.c" "$work/cpp/"
cmake -S "$work/cpp" -B "$work/cpp/build" -DCMAKE_PREFIX_PATH="$prefix" >"$work/cpp.log" 2>&1 || { cat "$work/cpp.log"; fail "configure failed"; }
cmake --build "$work/cpp/build" >>"$work/cpp.log" 2>&1 || { cat "$work/cpp.log"; fail "build failed"; }
"$work/cpp/build/consumer" >"$work/cpp.txt" || fail "the C++ example exited $?"
(cd "$work/cpp/build" && ./consumer_c >c-cmake.txt) || fail "the C example, built by CMake, exited $?"

echo "==> C: cc with pkg-config --static ffl_draw"
# shellcheck disable=SC2046
cc -std=c99 -Wall -o "$work/app_c" "$work/app.c" $(pkg-config --cflags --libs --static ffl_draw) || fail "cc failed"
(cd "$work" && ./app_c >c.txt) || fail "the C example exited $?"
[ "$(head -c 8 "$work/frame.png" | od -An -tx1 | tr -d ' \n')" = 89504e470d0a1a0a ] || fail "frame.png is not a PNG"

echo "==> call script: $prefix/bin/ffl shade"
"$prefix/bin/ffl" shade "$work/lit.glc" >"$work/ffl.csv" || fail "ffl shade exited $?"
"$prefix/bin/ffl" shade "$work/lit.glc" --reference osmesa >"$work/osmesa.csv" || fail "ffl shade --reference osmesa exited $?"
[ "$(wc -l <"$work/ffl.csv")" -eq 4 ] || fail "ffl shade printed $(($(wc -l <"$work/ffl.csv") - 1)) rows, not 3"
"$prefix/bin/ffl" --version | tee "$work/version.txt" | grep -q 'Mesa [0-9]' || fail "ffl --version names no Mesa"
# The installed ffl finds its installed WebAssembly module (where ./run web built one to install).
if [ -f "$prefix/share/ffl/ffl_web.js" ]; then
  env -u FFL_WEB_MODULE "$prefix/bin/ffl" webgl "$work/lit.glc" --out "$work/page" >/dev/null || fail "ffl webgl exited $?"
  grep -q "ffl_web_frame" "$work/page/index.html" || fail "ffl webgl's page holds no module"
  echo "==> ffl webgl: a page with the installed module"
fi

# The first vertex's front colour four ways; the largest difference of each to ffl shade's.
row() { awk -F, 'NR == 2 { print $2, $3, $4, $5 }' "$1"; }
largest() { awk -v a="$1" -v b="$2" 'BEGIN { split(a, x, " "); split(b, y, " "); m = 0
                                            for (i = 1; i <= 4; ++i) { d = x[i] - y[i]; if (d < 0) d = -d; if (d > m) m = d }
                                            printf "%.3g", m }'; }
shade=$(row "$work/ffl.csv")
for pair in "C++:$(cat "$work/cpp.txt"):1e-6" "C:$(cat "$work/c.txt"):1e-6" "C/cmake:$(cat "$work/cpp/build/c-cmake.txt"):1e-6" "OSMesa:$(row "$work/osmesa.csv"):1e-4"; do
  IFS=: read -r who colour tolerance <<<"$pair"
  d=$(largest "$shade" "$colour")
  printf '  %-7s %s  |difference to ffl shade| %s (tolerance %s)\n' "$who" "$colour" "$d" "$tolerance"
  awk -v d="$d" -v t="$tolerance" 'BEGIN { exit !(d <= t) }' || fail "$who differs from ffl shade by $d"
done
echo "consumers: all three examples built and agree"

# A GLUT program ported without an edit: the installed compat headers first on the include path.
echo "==> GLUT: samples/glut/gears.c with -I$prefix/include/ffl/compat"
cc -o "$work/gears" -I"$prefix/include/ffl/compat" $(pkg-config --cflags ffl_draw) "$src/samples/glut/gears.c" \
  $(pkg-config --libs --static ffl_draw) -lm || fail "the GLUT program did not build against ffl"
FFL_GLUT_OUT="$work/gears.png" FFL_GLUT_PATH=cpu "$work/gears" || fail "the GLUT program did not draw"
[ -s "$work/gears.png" ] || fail "the GLUT program wrote no frame"
echo "consumers: the GLUT program built unedited and drew $(wc -c <"$work/gears.png") bytes of PNG"
