#!/usr/bin/env bash
# mpi_signal_stop.sh MORPHODEV EXPERIMENT WORKDIR MPIEXEC SIGNAL
# SIGINT or SIGTERM to every rank of an mpirun job (2 ranks on loopback, one run each), as
# Slurm signals every task of a job step: each rank ends its run at the next generation
# boundary, rank 0 alone prints how to resume, every run's generations.csv equals its
# checkpoint, no temporary file is left, and the resumed run (again under mpirun) ends
# identical to an uninterrupted one-process run. (A signal to mpirun itself reaches the ranks
# as SIGTERM only after odls_base_sigkill_timeout seconds, and SIGKILL follows as long after:
# docs/reliability.md, "Signals".)
set -euo pipefail
morphodev=$1 experiment=$2 work=$3 mpiexec=$4 signal=$5
source "$(dirname "$0")/lib.sh"
rm -rf "$work" && mkdir -p "$work"
[[ $signal == INT || $signal == TERM ]] || fail "signal INT or TERM"
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
mpirun=("$mpiexec" --oversubscribe -np 2 --mca btl self,tcp --mca btl_tcp_if_include lo
  --mca oob_tcp_if_include lo)
run=(run "$experiment" --runs 2 --threads 1 --quiet)
"${mpirun[@]}" "$morphodev" "${run[@]}" --out "$work/stopped" >/dev/null 2>"$work/stop.txt" &
pid=$!
# run_rows RUN: generation rows run-RUN has written.
run_rows() { grep -vc '^generation' "$work/stopped/run-$1/generations.csv" 2>/dev/null || true; }
# Both ranks have written a generation (rank r runs run r + 1).
while kill -0 "$pid" 2>/dev/null && [[ $(run_rows 01) -lt 1 || $(run_rows 02) -lt 1 ]]; do
  sleep 0.05
done
ranks=$(pgrep -P "$pid" || true)   # mpirun's children: the two morphodev processes
[[ $(wc -w <<<"$ranks") -eq 2 ]] || fail "expected 2 rank processes under mpirun, found: $ranks"
# shellcheck disable=SC2086
kill -s "$signal" $ranks
got=0; wait "$pid" || got=$?
cat "$work/stop.txt"
[[ $got -ne 0 ]] || fail "mpirun exited 0 after SIG$signal"
[[ $(grep -c "stopped by SIG$signal after the last whole generation" "$work/stop.txt") -eq 1 ]] ||
  fail "not exactly one stop message (rank 0's)"
grep -q "Resume with: morphodev run $experiment --out $work/stopped --runs 2 --resume" \
  "$work/stop.txt" || fail "no resume command"
grep -q "SIGKILL\|Killed\|crashed" "$work/stop.txt" && fail "a rank was killed, not stopped"
for r in 01 02; do
  written=$(run_rows $r)
  [[ $written -ge 1 && $written -lt 8 ]] || fail "run-$r stopped after $written generations"
  [[ $(checkpoint_rows "$work/stopped/run-$r/checkpoint.json") -eq $written ]] ||
    fail "run-$r: generations.csv and the checkpoint disagree"
  ls "$work/stopped/run-$r" | grep -q '\.tmp\.' && fail "run-$r: a temporary file was left behind"
done
timeout 600 "${mpirun[@]}" "$morphodev" "${run[@]}" --out "$work/stopped" --resume >/dev/null
"$morphodev" "${run[@]}" --out "$work/clean" >/dev/null
"$compare_results" "$work/clean" "$work/stopped"
echo "SIG$signal to both ranks: stopped cleanly, resumed identically"
