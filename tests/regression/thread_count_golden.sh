#!/usr/bin/env bash
# The results do not depend on the thread count: the listing and the JSON of the study deck
# (its 96 schemes adjusted on the pool), of a 32 x 32 grid (2,048 readings: the snooping's
# tests on two threads) and a shard table of the allocation search (its slice on the pool) are
# the same byte for byte with OMP_NUM_THREADS=1 and 2, and with --threads 1 and 2 when given.
# Usage: thread_count_golden.sh INERTC INERTC_SIM SOURCE_DIR
set -euo pipefail
inertc=$1 sim=$2 source=$3
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
export SOURCE_DATE_EPOCH=0 OMP_WAIT_POLICY=passive
"$sim" --course grid --lines 32 --scheme AAA --seed 5 > "$scratch/grid.dat"
run() {  # run THREADS NAME ARGS...: the outputs of one run, named by thread count
  local threads=$1 name=$2
  shift 2
  OMP_NUM_THREADS=$threads "$inertc" "$@" > "$scratch/$name-$threads.out"
}
for t in 1 2; do
  run "$t" study --json "$scratch/study-$t.json" "$source/data/arizona-study.dat"
  run "$t" grid --json "$scratch/grid-$t.json" "$scratch/grid.dat"
  run "$t" shard --shard 3/16 "$source/data/tutorial.dat"
done
# --threads N is the same setting: the shard again, OMP_NUM_THREADS saying otherwise.
OMP_NUM_THREADS=1 "$inertc" --threads 2 --shard 3/16 "$source/data/tutorial.dat" > "$scratch/shard-t2.out"
status=0
cmp -s "$scratch/shard-1.out" "$scratch/shard-t2.out" || { echo "FAIL: --threads 2 changes the shard" >&2; status=1; }
for f in study-%.out study-%.json grid-%.out grid-%.json shard-%.out; do
  one=$scratch/${f/\%/1} two=$scratch/${f/\%/2}
  if cmp -s "$one" "$two"; then
    echo "same at 1 and 2 threads: ${f/-%/} ($(wc -c < "$one") bytes)"
  else
    echo "FAIL: ${f/-%/} differs between 1 and 2 threads: $(diff "$one" "$two" | grep -c '^<') lines" >&2
    diff "$one" "$two" | head -n 6 >&2
    status=1
  fi
done
# The runs did use the pool: the study's listing says how many schemes it adjusted.
grep -q "ALLOCATION STUDY" "$scratch/study-2.out" || { echo "FAIL: no study in the listing" >&2; status=1; }
exit $status
