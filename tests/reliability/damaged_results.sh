#!/usr/bin/env bash
# damaged_results.sh MORPHODEV EXPERIMENT SUITE WORKDIR
# A stopped run's folder is damaged one way at a time; `--resume` must exit 2 naming the file
# and what is wrong and change no file; `--resume --recover` must then end identical to an
# uninterrupted run. In a suite, a damaged experiment does not keep the other from resuming.
set -euo pipefail
morphodev=$1 experiment=$2 suite=$3 work=$4
source "$(dirname "$0")/lib.sh"
rm -rf "$work" && mkdir -p "$work"
quiet=(--threads 1 --quiet)
"$morphodev" run "$experiment" --out "$work/clean" "${quiet[@]}" >/dev/null
"$morphodev" run "$experiment" --out "$work/base" --stop-after 2 "${quiet[@]}" >/dev/null
[[ -f $work/base/run-01/checkpoint.prev.json ]] || fail "no previous checkpoint kept"
[[ $(checkpoint_rows "$work/base/run-01/checkpoint.prev.json") -eq 1 ]] ||
  fail "the previous checkpoint is not one generation earlier"

fingerprint() { (cd "$1" && find . -type f -print0 | sort -z | xargs -0 sha256sum); }

# case NAME EXPECTED-STDERR-TEXT RECOVERABLE DAMAGE-COMMAND... (damages a copy of $from)
from=$work/base
case_() {
  local name=$1 expected=$2 recoverable=$3
  shift 3
  local dir=$work/$name
  cp -a "$from" "$dir"
  (cd "$dir" && eval "$@")
  local before; before=$(fingerprint "$dir")
  expect_exit 2 "$morphodev" run "$experiment" --out "$dir" --resume "${quiet[@]}" \
    >/dev/null 2>"$dir.stderr"
  grep -qF -- "$expected" "$dir.stderr" || { cat "$dir.stderr" >&2; fail "$name: expected: $expected"; }
  [[ $(fingerprint "$dir") == "$before" ]] || fail "$name: the refused resume changed files"
  echo "$name: refused: $(head -1 "$dir.stderr")"
  if [[ $recoverable == yes ]]; then
    "$morphodev" run "$experiment" --out "$dir" --resume --recover "${quiet[@]}" >/dev/null \
      2>"$dir.recover" || { cat "$dir.recover" >&2; fail "$name: --recover failed"; }
    "$compare_results" "$work/clean" "$dir" || fail "$name: recovered run differs"
    echo "$name: recovered identically"
  fi
}

r=run-01
case_ truncated_checkpoint "$r/checkpoint.json: /: not valid JSON at line 1" yes \
  "head -c 300 $r/checkpoint.json > t && mv t $r/checkpoint.json"
case_ corrupted_checkpoint "$r/checkpoint.json: /seed: expected seed" yes \
  "sed -i 's/\"seed\":[0-9]*/\"seed\":12345/' $r/checkpoint.json"
case_ corrupted_population "$r/checkpoint.json: /population" yes \
  "sed -i 's/\"num_outputs\":8/\"num_outputs\":\"x\"/' $r/checkpoint.json"
case_ short_csv "$r/generations.csv: /: 1 generation rows, but checkpoint.json has 2" yes \
  "sed -i '\$d' $r/generations.csv"
case_ long_csv "$r/generations.csv: /: 4 generation rows, but checkpoint.json has 2" yes \
  "tail -2 $r/generations.csv >> $r/generations.csv"
case_ cut_csv "$r/generations.csv: /: the last line is cut short" yes \
  "truncate -s -3 $r/generations.csv"
case_ edited_csv "$r/generations.csv: /: line 2 differs from the checkpoint's row" yes \
  "sed -i '2s/^0,/0,9/' $r/generations.csv"
case_ missing_champion "$r/champion.json: /: missing" yes "rm $r/champion.json"
case_ cut_species "$r/species.csv: /: the last line is cut short" yes \
  "truncate -s -2 $r/species.csv"
# Checkpoints and champions are checked against schemas/checkpoint.schema.json and
# schemas/champion.schema.json.
case_ schema_checkpoint "$r/checkpoint.json: /wall_seconds: expected a number, got a string" yes \
  "sed -i 's/\"wall_seconds\":[0-9.e+-]*/\"wall_seconds\":\"x\"/' $r/checkpoint.json"
case_ schema_champion "$r/champion.json: /fitnes: unknown key \"fitnes\"" yes \
  "sed -i 's/\"fitness\":/\"fitnes\":/' $r/champion.json"
# A finished run is not written again: only the check and --recover repair its files.
from=$work/clean
case_ finished_edited_species "$r/species.csv: /: line 2 differs from the checkpoint's row" yes \
  "sed -i '2s/,[0-9]*\$/,999/' $r/species.csv"
case_ finished_short_species "$r/species.csv: /: 2 species rows, but checkpoint.json has" yes \
  "sed -i '4,\$d' $r/species.csv"
from=$work/base
case_ edited_experiment "experiment.json: /seed: cannot resume: the experiment differs" no \
  "sed -i 's/\"seed\": 11/\"seed\": 12/' experiment.json"

# Results made before a parameter existed lack its key: they resume as if it had its default.
cp -a "$work/base" "$work/older"
/usr/bin/python3 -c '
import json, sys
path = sys.argv[1]
document = json.load(open(path))
del document["neat"]["population_stagnation_age"]
json.dump(document, open(path, "w"), indent=2)' "$work/older/experiment.json"
"$morphodev" run "$experiment" --out "$work/older" --resume "${quiet[@]}" >/dev/null
"$compare_results" "$work/clean" "$work/older" || fail "older: the resumed run differs"
case_ older_but_edited "experiment.json: /seed: cannot resume: the experiment differs" no \
  "sed -i 's/\"seed\": 11/\"seed\": 12/; /population_stagnation_age/d' experiment.json"

# A killed run may have written one generation past its checkpoint; that is not damage.
cp -a "$work/base" "$work/one_ahead"
cp "$work/base/$r/checkpoint.prev.json" "$work/one_ahead/$r/checkpoint.json"
"$morphodev" run "$experiment" --out "$work/one_ahead" --resume "${quiet[@]}" >/dev/null
"$compare_results" "$work/clean" "$work/one_ahead"

# Suite: the second experiment is damaged, the first still resumes to its end.
"$morphodev" run "$suite" --out "$work/suite" --stop-after 1 "${quiet[@]}" >/dev/null
rm "$work/suite/second/run-01/champion.json"
expect_exit 2 "$morphodev" run "$suite" --out "$work/suite" --resume "${quiet[@]}" \
  >/dev/null 2>"$work/suite.stderr"
grep -qF "second/run-01/champion.json: /: missing" "$work/suite.stderr" || fail "suite: no message"
[[ $(grep -vc '^generation' "$work/suite/first/run-01/generations.csv") -eq 3 ]] ||
  fail "suite: the undamaged experiment did not resume"
[[ $(grep -vc '^generation' "$work/suite/second/run-01/generations.csv") -eq 1 ]] ||
  fail "suite: the damaged experiment was touched"
echo "damaged results refused, recovered; suite resumed around the damage"
