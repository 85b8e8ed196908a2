#!/usr/bin/env bash
# Every GLU quadric and freeglut shape against libGLU's and freeglut's own calls
# (check_shapes.cpp), in a freeglut window on Xvfb.
# usage: check_shapes.sh BUILD_DIR
set -uo pipefail
work=$(mktemp -d)
# shellcheck source=compat_tests/glut/xvfb.sh
source "$(dirname "$0")/xvfb.sh"
start_xvfb "$work" || exit 1
"$1/glut/ffl_shape_check"
