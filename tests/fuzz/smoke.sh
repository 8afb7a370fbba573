#!/usr/bin/env bash
# The fuzz smoke test (CTest label `fuzz`): builds the libFuzzer target with clang (the `fuzz`
# preset) in BINARY_DIR, then runs it over the seed corpus and for a few thousand mutations.
# Exits 77 (CTest: skipped) when clang++ with libFuzzer is not on this machine.
#   tests/fuzz/smoke.sh SOURCE_DIR BINARY_DIR [COMPILER_LAUNCHER]
# A longer campaign: README.md, "Hardening".
set -euo pipefail
source_dir=$1 binary_dir=$2 launcher=${3:-}
runs=${INERTC_FUZZ_RUNS:-4000}
jobs=$(nproc 2>/dev/null || echo 2)

clang=$(command -v clang++ || true)
probe=$(mktemp -d)
trap 'rm -rf "$probe"' EXIT
echo 'extern "C" int LLVMFuzzerTestOneInput(const unsigned char*, unsigned long) { return 0; }' \
  > "$probe/probe.cpp"
if [ -z "$clang" ] || ! "$clang" -fsanitize=fuzzer "$probe/probe.cpp" -o "$probe/probe" 2> /dev/null; then
  echo "fuzz smoke test skipped: no clang++ with libFuzzer (Debian: clang, libclang-rt-14-dev)"
  exit 77
fi

cd "$source_dir"
mkdir -p "$binary_dir"
cmake --preset fuzz -B "$binary_dir" ${launcher:+-DCMAKE_CXX_COMPILER_LAUNCHER="$launcher"} \
  > "$binary_dir/configure.log" 2>&1 || { cat "$binary_dir/configure.log"; exit 1; }
cmake --build "$binary_dir" -j "$jobs" --target inertc_fuzz_deck

seeds="$binary_dir/seeds"
"$source_dir/tests/fuzz/make-seeds.sh" "$source_dir" "$seeds"
corpus="$binary_dir/corpus"
rm -rf "$corpus"
mkdir -p "$corpus"
export ASAN_OPTIONS=halt_on_error=1:abort_on_error=1:detect_leaks=1
export UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1
# One OpenMP thread: CHOLMOD's idle threads spin, and made one adjustment 10 times slower.
export OMP_NUM_THREADS=1
# New inputs go to $corpus; the seeds are only read. -timeout: one input that runs longer
# than this is a finding (a hang).
"$binary_dir/inertc_fuzz_deck" -runs="$runs" -max_total_time=300 -timeout=60 -rss_limit_mb=4096 \
  -dict="$source_dir/tests/fuzz/deck.dict" -artifact_prefix="$binary_dir/" -print_final_stats=1 \
  "$corpus" "$seeds"
