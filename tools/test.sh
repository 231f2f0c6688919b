#!/usr/bin/env bash
# One command: build everything (as tools/setup.sh does) and run the whole test suite.
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
bash "$here/tools/build.sh"
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
cd "$here/build"
ctest --output-on-failure -j "${MPS_TEST_JOBS:-2}" "$@"
