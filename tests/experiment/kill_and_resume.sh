#!/usr/bin/env bash
# kill_and_resume.sh MORPHODEV EXPERIMENT WORKDIR
# Runs the experiment cleanly; runs it again, kills it with SIGKILL several times at moments
# after checkpoints were written, resumes each time; the results must match, wall time aside,
# with fitness reuse on (its cache lives in the checkpoint).
set -euo pipefail
morphodev=$1 experiment=$2 work=$3
here=$(cd "$(dirname "$0")" && pwd)
rm -rf "$work" && mkdir -p "$work"
"$morphodev" run "$experiment" --out "$work/clean" --threads 2 --quiet >/dev/null

"$morphodev" run "$experiment" --out "$work/killed" --threads 2 --quiet >/dev/null &
pid=$!
kills=0
for target in 3 9 15; do                     # generations written (over both runs) before a kill
  while kill -0 "$pid" 2>/dev/null; do
    written=$(cat "$work"/killed/run-*/generations.csv 2>/dev/null | grep -vc '^generation' || true)
    [[ $written -ge $target ]] && break
    sleep 0.02
  done
  if kill -9 "$pid" 2>/dev/null; then kills=$((kills + 1)); fi
  wait "$pid" 2>/dev/null || true
  "$morphodev" run "$experiment" --out "$work/killed" --threads 1 --resume --quiet >/dev/null &
  pid=$!
done
wait "$pid"
echo "killed $kills times"
[[ $kills -ge 1 ]] || { echo "the run ended before it could be killed" >&2; exit 1; }
"$here/compare_results.sh" "$work/clean" "$work/killed"
# Fitness reuse was on and found something to reuse (the counts are compared above).
reused=$(awk -F, 'FNR > 1 { s += $(NF - 1) } END { print s + 0 }' "$work"/killed/run-*/generations.csv)
[[ $reused -gt 0 ]] || { echo "no evaluation was reused" >&2; exit 1; }
echo "reused $reused evaluations"
# Without --resume or --force an existing folder is left alone.
if "$morphodev" run "$experiment" --out "$work/clean" --quiet >/dev/null 2>"$work/refusal.txt"; then
  echo "an existing output folder was overwritten" >&2; exit 1
fi
grep -q "use --resume" "$work/refusal.txt"
echo "kill and resume: identical results"
