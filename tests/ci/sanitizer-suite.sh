#!/usr/bin/env bash
# The whole test suite built with AddressSanitizer and UndefinedBehaviorSanitizer (the
# `sanitize` preset: GCC, -O1, asserts on, every report fatal), benchmarks excluded.
#   tests/ci/sanitizer-suite.sh SOURCE_DIR BINARY_DIR [COMPILER_LAUNCHER]
# By hand, the same: cmake --preset sanitize && cmake --build --preset sanitize &&
# ctest --preset sanitize
set -euo pipefail
source_dir=$1 binary_dir=$2 launcher=${3:-}
jobs=$(nproc 2>/dev/null || echo 2)
cd "$source_dir"
cmake --preset sanitize -B "$binary_dir" ${launcher:+-DCMAKE_CXX_COMPILER_LAUNCHER="$launcher"} \
  > "$binary_dir.configure.log" 2>&1 || { cat "$binary_dir.configure.log"; exit 1; }
cmake --build "$binary_dir" -j "$jobs"
export ASAN_OPTIONS=halt_on_error=1:abort_on_error=1:detect_leaks=1:strict_string_checks=1
export UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1
ctest --test-dir "$binary_dir" -LE '^bench$' -j "$jobs" --output-on-failure --timeout 1500
