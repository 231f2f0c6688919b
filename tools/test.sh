#!/usr/bin/env bash
# One command: build everything (as tools/setup.sh does) and run the whole test suite.
# Usage: tools/test.sh [--lammps 4Feb2025|4Jul2026] [ctest arguments...]
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
if [ "${1:-}" = --lammps ]; then
  export MPS_LAMMPS_VERSION=${2:?usage: test.sh [--lammps VERSION] [ctest arguments]}
  shift 2
fi
bash "$here/tools/build.sh"
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
cd "$here/build"
echo "test: ctest -j ${MPS_TEST_JOBS:-2} (about 10 min on 2 cores)"
ctest --output-on-failure -j "${MPS_TEST_JOBS:-2}" "$@"
