#!/usr/bin/env bash
# mpi_equivalence.sh MORPHODEV EXPERIMENT WORKDIR MPIEXEC
# The same experiment with 2 MPI ranks on loopback and in one process gives the same results.
set -euo pipefail
morphodev=$1 experiment=$2 work=$3 mpiexec=$4
here=$(cd "$(dirname "$0")" && pwd)
rm -rf "$work" && mkdir -p "$work"
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
"$morphodev" run "$experiment" --out "$work/single" --threads 2 --quiet >/dev/null
timeout 300 "$mpiexec" --oversubscribe -np 2 --mca btl self,tcp --mca btl_tcp_if_include lo \
  --mca oob_tcp_if_include lo "$morphodev" run "$experiment" --out "$work/mpi" --threads 1 --quiet >/dev/null
"$here/compare_results.sh" "$work/single" "$work/mpi"
echo "mpi: identical results"
