#!/usr/bin/env bash
# second_writer.sh MORPHODEV EXPERIMENT WORKDIR
# While a run writes a folder, a second `morphodev run --resume` on it is refused at once with
# exit 2 and the holder's pid and host; a lock file left by a killed run is taken over.
set -euo pipefail
morphodev=$1 experiment=$2 work=$3
source "$(dirname "$0")/lib.sh"
rm -rf "$work" && mkdir -p "$work"
"$morphodev" run "$experiment" --out "$work/out" --threads 1 --quiet >/dev/null &
pid=$!
while kill -0 "$pid" 2>/dev/null && [[ ! -s $work/out/.morphodev.lock ]]; do sleep 0.02; done
expect_exit 2 "$morphodev" run "$experiment" --out "$work/out" --resume --quiet 2>"$work/second.txt"
cat "$work/second.txt"
grep -q "out/.morphodev.lock: /: the output folder is in use by another morphodev run (pid $pid on host $(hostname)" "$work/second.txt" ||
  fail "the refusal does not name the holder"
kill -9 "$pid"; wait "$pid" 2>/dev/null || true
[[ -s $work/out/.morphodev.lock ]] || fail "a killed run should leave its lock file"
"$morphodev" run "$experiment" --out "$work/out" --resume --quiet >/dev/null 2>"$work/third.txt"
grep -q "taking over a stale lock (pid $pid on host" "$work/third.txt" || fail "stale lock not reported"
[[ ! -e $work/out/.morphodev.lock ]] || fail "the lock file should be removed at the end"
echo "second writer refused, stale lock taken over"
