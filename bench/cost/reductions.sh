#!/usr/bin/env bash
# MPI_Allreduce calls per time step of the paper's 2D scene (examples/coldspray/in.coldspray,
# defaults: updated reference, fix mps/dt) on 2 ranks, counted on rank 0 by a PMPI wrapper
# (count_allreduce.c, LD_PRELOAD). The scene runs to two times; the difference of the counts
# over the difference of the steps is what a step costs, LAMMPS's own neighbour check and the
# deck's thermo reductions included. With --old PLUGIN both are counted side by side.
#
# Usage: bench/cost/reductions.sh [--old PLUGIN] [--new PLUGIN] [--lmp PATH]
set -euo pipefail
HERE=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
ROOT=$(cd "$HERE/../.." && pwd)
OLD="" NEW=$ROOT/build/mpsplugin.so LMP_BIN=""
while [ $# -gt 0 ]; do
  case $1 in
    --old) OLD=$2; shift 2 ;;
    --new) NEW=$2; shift 2 ;;
    --lmp) LMP_BIN=$2; shift 2 ;;
    -h|--help) sed -n '2,/^set -euo/p' "$0" | sed '$d; s/^# \{0,1\}//'; exit 0 ;;
    *) echo "reductions.sh: unknown argument '$1' (see --help)" >&2; exit 2 ;;
  esac
done
source "$HERE/../lmp_binary.sh"
resolve_lmp
mpi_env
OUT=$ROOT/build/bench/reductions
mkdir -p "$OUT"
mpicc -shared -fPIC -O2 -o "$OUT/libcount.so" "$HERE/count_allreduce.c"
DECK=$ROOT/examples/coldspray/in.coldspray
count() { # count PLUGIN TIME -> "calls steps"
  local dir=$OUT/run_$2
  mkdir -p "$dir"
  local calls
  calls=$(cd "$dir" && mpirun -np 2 -x LD_PRELOAD="$OUT/libcount.so" "$LMP_BIN" -in "$DECK" \
            -var src "$ROOT/examples/coldspray" -var plugin "$1" -var time "$2" -log log.txt \
            -screen none 2>&1 | sed -n 's/^count_allreduce: \([0-9]*\) .*/\1/p')
  echo "$calls $(awk '/^Loop time/ {print $9; exit}' "$dir/log.txt")"
}
printf '| plugin | steps to 10 us | calls | steps to 20 us | calls | Allreduce per step |\n'
printf '|---|---|---|---|---|---|\n'
for p in $OLD $NEW; do
  p=$(absolute_path "$p")
  read -r c1 s1 <<<"$(count "$p" 10e-6)"
  read -r c2 s2 <<<"$(count "$p" 20e-6)"
  awk -v p="$p" -v s1="$s1" -v c1="$c1" -v s2="$s2" -v c2="$c2" \
    'BEGIN {printf "| %s | %s | %s | %s | %s | %.2f |\n", p, s1, c1, s2, c2, (c2 - c1) / (s2 - s1)}' 
done
