#!/usr/bin/env bash
# Gathers the fuzzer's seed corpus into DIR: the shipped decks (data/*.dat), the bad decks of
# the catalogue (tests/data/bad-decks), the inputs the fuzzer once failed on
# (tests/data/fuzz-findings: every smoke run checks them again) and the hand-made seeds here
# (tests/fuzz/seeds).
#   tests/fuzz/make-seeds.sh SOURCE_DIR DIR
set -euo pipefail
source_dir=$1 dir=$2
rm -rf "$dir"
mkdir -p "$dir"
for f in "$source_dir"/data/*.dat "$source_dir"/tests/data/bad-decks/*.dat \
  "$source_dir"/tests/data/fuzz-findings/*.dat "$source_dir"/tests/fuzz/seeds/*; do
  [ -f "$f" ] || continue
  cp "$f" "$dir/$(basename "$(dirname "$f")")-$(basename "$f")"
done
