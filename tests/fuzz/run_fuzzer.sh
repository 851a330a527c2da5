#!/usr/bin/env bash
# run_fuzzer.sh FUZZER SECONDS WORK SEED_DIR...
# Fuzzes for SECONDS from the seeds (new inputs go to WORK/corpus, findings to WORK/findings);
# prints the executions; fails on any finding.
set -euo pipefail
fuzzer=$1 seconds=$2 work=$3
shift 3
mkdir -p "$work/corpus" "$work/findings"
seeds=()
for dir in "$@"; do [[ -d $dir ]] && seeds+=("$dir"); done
status=0
"$fuzzer" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -max_len=65536 \
  -print_final_stats=1 -artifact_prefix="$work/findings/" "$work/corpus" "${seeds[@]}" \
  >"$work/log.txt" 2>&1 || status=$?
grep -E "^stat::number_of_executed_units|^stat::peak_rss_mb|^#[0-9]+ *DONE" "$work/log.txt" || true
if [[ $status -ne 0 ]]; then
  tail -60 "$work/log.txt" >&2
  echo "finding kept in $work/findings; add it to tests/fuzz/regressions/$(basename "$fuzzer" | sed 's/^fuzz_//')/ once fixed" >&2
fi
exit "$status"
