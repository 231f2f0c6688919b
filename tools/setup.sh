#!/usr/bin/env bash
# One command: install what is missing, fetch and build LAMMPS (cached), build the plugin, and
# run the main example on 2 MPI ranks.
# Usage: tools/setup.sh [--lammps 4Feb2025|4Jul2026]   (or MPS_LAMMPS_VERSION; default 4Feb2025)
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
if [ "${1:-}" = --lammps ]; then
  export MPS_LAMMPS_VERSION=${2:?usage: setup.sh [--lammps VERSION]}
  shift 2
fi
[ $# -eq 0 ] || { echo "usage: setup.sh [--lammps 4Feb2025|4Jul2026]" >&2; exit 2; }
start=$(date +%s)
bash "$here/tools/build.sh"
lmp=$(sed -n 's/^LAMMPS_EXECUTABLE:FILEPATH=//p' "$here/build/CMakeCache.txt")
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
example=${MPS_EXAMPLE:-coldspray}
deck=${MPS_DECK:-in.coldspray}
echo "setup: running examples/$example/$deck on 2 ranks (log: build/log.$example)"
cd "$here/examples/$example"
mpirun --oversubscribe -np 2 "$lmp" -in "$deck" -var plugin "$here/build/mpsplugin.so" \
  -log "$here/build/log.$example" </dev/null | grep -E "^(MPS|ERROR|WARNING)|Loop time|Total wall"
echo "setup: done in $(( $(date +%s) - start )) s; plugin: $here/build/mpsplugin.so, lmp: $lmp"
