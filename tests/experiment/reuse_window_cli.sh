#!/usr/bin/env bash
# reuse_window_cli.sh MORPHODEV EXPERIMENT
# --reuse-generations takes a positive whole number: 0 is refused with exit code 2 and a
# message naming the option and the range, by `run` and by `bench study`, before anything runs.
set -uo pipefail
morphodev=$1 experiment=$2
for command in "run $experiment --out /nonexistent/never-written" "bench study --generations 1"; do
  # shellcheck disable=SC2086
  message=$("$morphodev" $command --reuse-generations 0 2>&1 >/dev/null)
  code=$?
  [[ $code -eq 2 ]] || { echo "morphodev $command --reuse-generations 0: exit $code, expected 2" >&2; exit 1; }
  grep -q -- "--reuse-generations: Value 0 not in range 1 to 1000000" <<<"$message" ||
    { echo "morphodev $command: unexpected message: $message" >&2; exit 1; }
done
echo "--reuse-generations 0 refused by run and bench study"
