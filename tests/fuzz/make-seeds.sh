#!/usr/bin/env bash
# Gathers a fuzz target's seed corpus into DIR.
#   tests/fuzz/make-seeds.sh SOURCE_DIR DIR [deck|tables]
# deck (inertc_fuzz_deck, the default): the shipped decks (data/*.dat), the bad decks of the
# catalogue (tests/data/bad-decks), the inputs the fuzzer once failed on
# (tests/data/fuzz-findings: every smoke run checks them again) and the hand-made seeds here
# (tests/fuzz/seeds: the tutorial deck numbered wide, with its *MK* positions blank for --plan,
# with *ST*SEARCH and *ST*EXHAUSTIVE cards, and moved across the meridian of 180 degrees).
# tables (inertc_fuzz_tables): the table of prior results of the tests (tests/data/appendix1.txt),
# the inputs of past findings (tests/data/fuzz-findings-tables) and tests/fuzz/seeds-tables: the
# tables of `inertc --shard` on data/tutorial.dat, of small slices as written, and on
# data/arizona.dat over the whole space (1/1, and 1/2 with 2/2 joined by a "#%%" line) with the
# confidence set cut to its first runs of members (the counts of its "#! set" line to match),
# so that a seed that merges is a few KB, not 80.
set -euo pipefail
source_dir=$1 dir=$2 kind=${3:-deck}
case "$kind" in
  deck)
    inputs=("$source_dir"/data/*.dat "$source_dir"/tests/data/bad-decks/*.dat
      "$source_dir"/tests/data/fuzz-findings/*.dat "$source_dir"/tests/fuzz/seeds/*) ;;
  tables)
    inputs=("$source_dir"/tests/data/appendix1.txt "$source_dir"/tests/data/fuzz-findings-tables/*
      "$source_dir"/tests/fuzz/seeds-tables/*) ;;
  *) echo "make-seeds.sh: expected deck or tables, found \"$kind\"" >&2; exit 64 ;;
esac
rm -rf "$dir"
mkdir -p "$dir"
for f in "${inputs[@]}"; do
  [ -f "$f" ] || continue
  cp "$f" "$dir/$(basename "$(dirname "$f")")-$(basename "$f")"
done
