# Shared helpers of the reliability scripts (sourced).
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
compare_results=$here/../experiment/compare_results.sh

# rows FOLDER: generation rows written in FOLDER's runs so far.
rows() { cat "$1"/run-*/generations.csv 2>/dev/null | grep -vc '^generation' || true; }

# wait_rows PID FOLDER N: waits until N rows are written or PID has ended.
wait_rows() {
  while kill -0 "$1" 2>/dev/null && [[ $(rows "$2") -lt $3 ]]; do sleep 0.05; done
}

# expect_exit CODE COMMAND...: runs COMMAND, fails unless it exits with CODE.
expect_exit() {
  local want=$1 got=0
  shift
  "$@" || got=$?
  [[ $got -eq $want ]] || { echo "expected exit $want, got $got: $*" >&2; exit 1; }
}

# checkpoint_rows FILE: number of rows a checkpoint holds.
checkpoint_rows() {
  /usr/bin/python3 -c 'import json,sys; print(len(json.load(open(sys.argv[1]))["rows"]))' "$1"
}

fail() { echo "$*" >&2; exit 1; }
