#!/usr/bin/env bash
# signal_stop.sh MORPHODEV EXPERIMENT WORKDIR SIGNAL
# SIGINT or SIGTERM mid-run: the program ends at the next generation boundary with exit
# 128 + signal, prints how to resume, leaves generations.csv equal to its checkpoint, and the
# resumed run ends identical to an uninterrupted one.
set -euo pipefail
morphodev=$1 experiment=$2 work=$3 signal=$4
source "$(dirname "$0")/lib.sh"
rm -rf "$work" && mkdir -p "$work"
case $signal in INT) code=130 ;; TERM) code=143 ;; *) fail "signal INT or TERM" ;; esac
# setsid: a background job of a non-interactive shell would ignore SIGINT.
setsid "$morphodev" run "$experiment" --out "$work/stopped" --threads 1 --quiet >/dev/null 2>"$work/stop.txt" &
pid=$!
wait_rows "$pid" "$work/stopped" 1
kill -s "$signal" "$pid"
got=0; wait "$pid" || got=$?
cat "$work/stop.txt"
[[ $got -eq $code ]] || fail "expected exit $code after SIG$signal, got $got"
grep -q "stopped by SIG$signal" "$work/stop.txt" || fail "no stop message"
grep -q "Resume with: morphodev run $experiment --out $work/stopped --resume" "$work/stop.txt" ||
  fail "no resume command"
written=$(rows "$work/stopped")
[[ $written -ge 1 && $written -lt 8 ]] || fail "stopped after $written generations"
[[ $(checkpoint_rows "$work/stopped/run-01/checkpoint.json") -eq $written ]] ||
  fail "generations.csv and the checkpoint disagree"
ls "$work/stopped/run-01" | grep -q '\.tmp\.' && fail "a temporary file was left behind"
"$morphodev" run "$experiment" --out "$work/stopped" --threads 1 --resume --quiet >/dev/null
"$morphodev" run "$experiment" --out "$work/clean" --threads 1 --quiet >/dev/null
"$compare_results" "$work/clean" "$work/stopped"
echo "SIG$signal: stopped cleanly after $written generations, resumed identically"
