#!/usr/bin/env bash
# ctest's consumer.install: cmake --install BUILD_DIR into a fresh prefix, then the README's
# examples built against it (check_consumers.sh).   check_install.sh BUILD_DIR SOURCE_DIR
set -euo pipefail
build=$(realpath "$1") src=$(realpath "$2")
prefix="$build/consumer/prefix"
rm -rf "$prefix"
cmake --install "$build" --prefix "$prefix" >"$build/consumer-install.log"
bash "$src/compat_tests/consumer/check_consumers.sh" "$src" "$prefix" "$build/consumer/work"
