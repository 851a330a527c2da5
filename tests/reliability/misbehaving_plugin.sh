#!/usr/bin/env bash
# misbehaving_plugin.sh MORPHODEV EXPERIMENT WORKDIR MODE
# The fixture fitness plugin misbehaves from the second generation on (after 24 evaluations).
#   throw, nan: the run completes; those evaluations count as failed; the message shows once.
#   segfault:   the process dies by SIGSEGV with a crash message; the checkpoint is whole and
#               --resume (plugin behaving again) ends identical to a clean run.
#   hang:       the watchdog (--evaluation-limit 1) ends the process with exit 3; same resume.
set -euo pipefail
morphodev=$1 experiment=$2 work=$3 mode=$4
source "$(dirname "$0")/lib.sh"
rm -rf "$work" && mkdir -p "$work"
run=("$morphodev" run "$experiment" --threads 1 --quiet)
got=0
# --no-reuse: every evaluation is simulated (a result reused from the fitness cache is not).
MORPHODEV_FIXTURE_MISBEHAVE=$mode MORPHODEV_FIXTURE_AFTER=24 "${run[@]}" --out "$work/bad" \
  --evaluation-limit 1 --no-reuse >/dev/null 2>"$work/stderr.txt" || got=$?
cat "$work/stderr.txt"
csv=$work/bad/run-01/generations.csv
failed_column() {
  awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) if ($i == "failed_evaluations") c = i; next }
           { print $c }' "$csv" | tr '\n' ' '
}
case $mode in
  throw | nan)
    [[ $got -eq 0 ]] || fail "$mode: expected the run to complete, exit $got"
    [[ $(failed_column) == "0 24 24 24 " ]] || fail "$mode: failed_evaluations: $(failed_column)"
    [[ $mode == throw ]] && message="an evaluation threw: fixture_misbehaving: deliberately throws"
    [[ $mode == nan ]] && message='fitness plugin "fitness.fixture_misbehaving" returned nan'
    [[ $(grep -cF "failed evaluation: $message" "$work/stderr.txt") -eq 1 ]] ||
      fail "$mode: the message is not shown exactly once"
    echo "$mode: 72 failed evaluations, one message"
    ;;
  segfault | hang)
    [[ $mode == segfault ]] && want=139 text="crashed (most likely in a plugin)"
    # Sanitizer builds: the sanitizer reports the crash itself (and exits its own way).
    [[ $mode == segfault && -n ${MORPHODEV_SANITIZED:-} ]] && want=any text="SEGV on unknown address"
    [[ $mode == hang ]] && want=3 text="has not returned after 1 s (--evaluation-limit); a plugin hangs"
    if [[ $want == any ]]; then
      [[ $got -ne 0 ]] || fail "$mode: expected the process to fail, exit 0"
    else
      [[ $got -eq $want ]] || fail "$mode: expected exit $want, got $got"
    fi
    grep -qF "$text" "$work/stderr.txt" || fail "$mode: no message"
    [[ $(rows "$work/bad") -eq 1 && $(checkpoint_rows "$work/bad/run-01/checkpoint.json") -eq 1 ]] ||
      fail "$mode: the first generation's checkpoint is not intact"
    "${run[@]}" --out "$work/bad" --resume --no-reuse >/dev/null
    "${run[@]}" --out "$work/clean" --no-reuse >/dev/null
    "$compare_results" "$work/clean" "$work/bad"
    echo "$mode: process ended (exit $got), checkpoint intact, resumed identically"
    ;;
  *) fail "unknown mode $mode" ;;
esac
