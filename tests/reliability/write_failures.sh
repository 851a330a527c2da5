#!/usr/bin/env bash
# write_failures.sh MORPHODEV EXPERIMENT WORKDIR
# Disk full and a read-only folder mid-run: the run stops with exit 1 and a message naming the
# file and the system's reason, the last checkpoint stays whole, and --resume continues when
# the space (or write access) is back, ending identical to an uninterrupted run.
# As root it uses a small tmpfs; otherwise `ulimit -f` for the full disk and chmod for the
# read-only folder.
set -euo pipefail
morphodev=$1 experiment=$2 work=$3
source "$(dirname "$0")/lib.sh"
mnt=$work/mnt
cleanup() { mountpoint -q "$mnt" 2>/dev/null && umount "$mnt"; chmod -R u+w "$work" 2>/dev/null || true; }
trap cleanup EXIT
cleanup
rm -rf "$work" && mkdir -p "$mnt"
quiet=(--threads 1 --quiet)
"$morphodev" run "$experiment" --out "$work/clean" "${quiet[@]}" >/dev/null
full=$(du -sb "$work/clean" | cut -f1)
use_tmpfs=no
if [[ $(id -u) -eq 0 ]] && mount -t tmpfs -o size=$((full / 2)) tmpfs "$mnt" 2>/dev/null; then
  use_tmpfs=yes
fi
out=$mnt/out

# Whole state: the checkpoint parses and matches generations.csv (what --resume checks).
intact() {
  for run in "$out"/run-*; do
    [[ -f $run/checkpoint.json ]] || continue
    [[ $(checkpoint_rows "$run/checkpoint.json") -le $(grep -vc '^generation' "$run/generations.csv") ]] ||
      fail "$run: the checkpoint is ahead of generations.csv"
  done
  ! ls "$out"/run-* 2>/dev/null | grep -q '\.tmp\.' || fail "temporary files left behind"
}

echo "disk full ($([[ $use_tmpfs == yes ]] && echo "tmpfs of $((full / 2)) bytes" || echo "ulimit -f"))"
got=0
if [[ $use_tmpfs == yes ]]; then
  "$morphodev" run "$experiment" --out "$out" "${quiet[@]}" >/dev/null 2>"$work/full.txt" || got=$?
else
  (trap '' XFSZ; ulimit -f $((full / 2048)); exec "$morphodev" run "$experiment" --out "$out" \
    "${quiet[@]}") >/dev/null 2>"$work/full.txt" || got=$?
fi
cat "$work/full.txt"
[[ $got -eq 1 ]] || fail "disk full: expected exit 1, got $got"
grep -Eq "cannot write the file \((write|fsync|close|open).*(No space left on device|File too large)\)" \
  "$work/full.txt" || fail "disk full: unclear message"
intact
[[ $use_tmpfs == yes ]] && mount -o remount,size=64m "$mnt"
"$morphodev" run "$experiment" --out "$out" --resume "${quiet[@]}" >/dev/null
"$compare_results" "$work/clean" "$out"
echo "disk full: stopped, intact, resumed identically"

echo "read-only folder"
rm -rf "$out"
"$morphodev" run "$experiment" --out "$out" --stop-after 1 "${quiet[@]}" >/dev/null
if [[ $use_tmpfs == yes ]]; then mount -o remount,ro "$mnt"; else chmod -R a-w "$out"; fi
before=$(cd "$out" && find . -type f -print0 | sort -z | xargs -0 sha256sum)
got=0
"$morphodev" run "$experiment" --out "$out" --resume "${quiet[@]}" >/dev/null 2>"$work/ro.txt" || got=$?
cat "$work/ro.txt"
[[ $got -eq 1 ]] || fail "read-only: expected exit 1, got $got"
grep -Eq "(Read-only file system|Permission denied)" "$work/ro.txt" || fail "read-only: unclear message"
[[ $(cd "$out" && find . -type f -print0 | sort -z | xargs -0 sha256sum) == "$before" ]] ||
  fail "read-only: files changed"
if [[ $use_tmpfs == yes ]]; then mount -o remount,rw "$mnt"; else chmod -R u+w "$out"; fi
"$morphodev" run "$experiment" --out "$out" --resume "${quiet[@]}" >/dev/null
"$compare_results" "$work/clean" "$out"
echo "read-only: refused, intact, resumed identically"
