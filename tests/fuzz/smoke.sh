#!/usr/bin/env bash
# The fuzz smoke test (CTest label `fuzz`): builds the two libFuzzer targets with clang (the
# `fuzz` preset) in BINARY_DIR, then runs each over its seed corpus (make-seeds.sh: the inputs
# of past findings among them) and for a few thousand mutations: inertc_fuzz_deck (decks),
# inertc_fuzz_tables (the tables of --compare). Exits 77 (CTest: skipped) when clang++ with
# libFuzzer is not on this machine.
#   tests/fuzz/smoke.sh SOURCE_DIR BINARY_DIR [COMPILER_LAUNCHER]
# INERTC_FUZZ_RUNS, INERTC_FUZZ_TABLES_RUNS: the mutations of each (default 4000, 2000).
# A longer campaign: README.md, "Hardening".
set -euo pipefail
source_dir=$1 binary_dir=$2 launcher=${3:-}
deck_runs=${INERTC_FUZZ_RUNS:-4000}
tables_runs=${INERTC_FUZZ_TABLES_RUNS:-2000}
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
cmake --build "$binary_dir" -j "$jobs" --target inertc_fuzz_deck inertc_fuzz_tables

export ASAN_OPTIONS=halt_on_error=1:abort_on_error=1:detect_leaks=1
export UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1
# One OpenMP thread: CHOLMOD's idle threads spin, and made one adjustment 10 times slower.
export OMP_NUM_THREADS=1

# fuzz KIND RUNS SECONDS DICTIONARY: the target inertc_fuzz_KIND over its seeds (read only),
# then RUNS mutations (new inputs go to its own corpus), at most SECONDS in all. -timeout: one
# input that runs longer than this is a finding (a hang).
fuzz() {
  local kind=$1 runs=$2 seconds=$3 dict=$4
  local seeds="$binary_dir/seeds-$kind" corpus="$binary_dir/corpus-$kind"
  "$source_dir/tests/fuzz/make-seeds.sh" "$source_dir" "$seeds" "$kind"
  rm -rf "$corpus"
  mkdir -p "$corpus"
  echo "== inertc_fuzz_$kind: $(ls "$seeds" | wc -l) seeds, $runs runs"
  "$binary_dir/inertc_fuzz_$kind" -runs="$runs" -max_total_time="$seconds" -timeout=60 \
    -rss_limit_mb=4096 -dict="$source_dir/tests/fuzz/$dict" -artifact_prefix="$binary_dir/$kind-" \
    -print_final_stats=1 "$corpus" "$seeds"
}
fuzz deck "$deck_runs" 300 deck.dict
fuzz tables "$tables_runs" 120 tables.dict
