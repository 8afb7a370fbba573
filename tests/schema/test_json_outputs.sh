#!/usr/bin/env bash
# Every JSON document the shipped decks give validates against docs/inertc.schema.json: the
# --json of every data/*.dat, of one with VCE= and --crs, of one with ESTIMATOR=DANISH, of one
# whose far-reading trial is made, of --plan (with simulated surveys), of --compare on the thesis'
# Appendix 1 and of a merged --shard search; and the validator refuses what the contract forbids.
# (--check writes no JSON: it refuses --json.)
# Usage: test_json_outputs.sh INERTC SOURCE_DIR PYTHON3
set -euo pipefail
inertc=$1 source=$2 python=$3
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
export SOURCE_DATE_EPOCH=0
schema="$source/docs/inertc.schema.json"
"$python" -c 'import jsonschema' || { echo "FAIL: $python has no jsonschema (python3-jsonschema, cmake/debian-packages-test.txt)" >&2; exit 1; }
files=()
for deck in "$source"/data/*.dat; do
  name=$(basename "$deck" .dat)
  "$inertc" --json "$scratch/$name.json" "$deck" > /dev/null
  files+=("$scratch/$name.json")
done
# The members no shipped deck writes: variance components (VCE=COMPONENT as a fourth card) and
# projected coordinates (--crs, NAD 83 / UTM 12N).
{ sed -n 1,3p "$source/data/arizona.dat"; echo "      *OP*VCE=COMPONENT"; sed -n '4,$p' "$source/data/arizona.dat"; } > "$scratch/vce.dat"
"$inertc" --crs EPSG:26912 --json "$scratch/vce-crs.json" "$scratch/vce.dat" > /dev/null
files+=("$scratch/vce-crs.json")
# The robust estimation (ESTIMATOR=DANISH) of the same deck with 15 m planted in the elevation
# (columns 49-57) of the card with sequence 590.
{ sed -n 1,3p "$source/data/arizona.dat"; echo "      *OP*ESTIMATOR=DANISH"
  sed -n '4,$p' "$source/data/arizona.dat" |
    awk '/^   590\*MK\*/ { printf "%s%9.3f%s\n", substr($0, 1, 48), substr($0, 49, 9) + 15, substr($0, 58); next } { print }'
} > "$scratch/robust.dat"
"$inertc" --json "$scratch/robust.json" "$scratch/robust.dat" > /dev/null
grep -q '"robust"' "$scratch/robust.json"
files+=("$scratch/robust.json")
# The far-reading trial: line 40's station number 1005 typed 1006 (columns 11-14), a deck that
# does not converge as read.
awk 'NR == 40 { print substr($0, 1, 10) "1006" substr($0, 15); next } { print }' \
  "$source/data/arizona.dat" > "$scratch/typo.dat"
"$inertc" --json "$scratch/typo.json" "$scratch/typo.dat" > /dev/null
grep -q '"far_reading_trial"' "$scratch/typo.json"
files+=("$scratch/typo.json")
"$inertc" --plan --simulate 2 --json "$scratch/plan.json" "$source/data/tutorial.dat" > /dev/null
files+=("$scratch/plan.json")
"$inertc" --compare "$source/tests/data/appendix1.txt" --json "$scratch/compare.json" > /dev/null
files+=("$scratch/compare.json")
for k in 1 2; do "$inertc" --shard "$k/2" "$source/data/tutorial.dat" > "$scratch/shard-$k.txt"; done
"$inertc" --compare "$scratch/shard-1.txt" "$scratch/shard-2.txt" --json "$scratch/search.json" > /dev/null
files+=("$scratch/search.json")
# --json - writes the same document to standard output.
"$inertc" --json - "$source/data/tutorial.dat" > "$scratch/stdout.json"
cmp "$scratch/stdout.json" "$scratch/tutorial.json"
"$python" "$source/tests/schema/validate_json.py" "$schema" "${files[@]}"
"$python" "$source/tests/schema/validate_json.py" --self-test "$schema" "$scratch/arizona.json"
