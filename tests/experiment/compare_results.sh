#!/usr/bin/env bash
# compare_results.sh A B: the two results folders hold the same results, wall time aside.
set -euo pipefail
a=$1 b=$2
strip_wall() { sed 's/,[^,]*$//' "$1"; }   # wall_s is the last column
cmp "$a/summary.csv" "$b/summary.csv"
cmp "$a/experiment.json" "$b/experiment.json"
count=0
for run in "$a"/run-*; do
  name=$(basename "$run")
  diff <(strip_wall "$run/generations.csv") <(strip_wall "$b/$name/generations.csv")
  cmp "$run/champion.json" "$b/$name/champion.json"
  cmp "$run/species.csv" "$b/$name/species.csv"
  count=$((count + 1))
done
[[ $count -gt 0 ]] || { echo "no runs in $a" >&2; exit 1; }
