#!/usr/bin/env bash
# The whole test suite built with AddressSanitizer and UndefinedBehaviorSanitizer (the
# `sanitize` preset: GCC, -O1, asserts on, every report fatal), benchmarks excluded, and the
# long repetitions of tests/ci/sanitizer-skip.txt.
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
# The tests of sanitizer-skip.txt are left out: each name must still be a test's.
names=$(ctest --test-dir "$binary_dir" -N | sed -n 's/^ *Test *#[0-9]*: //p')
skip=""
while IFS= read -r name; do
  case "$name" in '' | '#'*) continue ;; esac
  if ! grep -qxF -- "$name" <<< "$names"; then
    echo "sanitizer-skip.txt names \"$name\", which is no test: correct the list" >&2
    exit 1
  fi
  skip+="${skip:+|}$(sed 's/[][\\.^$*+?(){}|]/\\&/g' <<< "$name")"
done < "$source_dir/tests/ci/sanitizer-skip.txt"
ctest --test-dir "$binary_dir" -LE '^bench$' ${skip:+-E "^($skip)\$"} -j "$jobs" \
  --output-on-failure --timeout 1500
