#!/usr/bin/env bash
# Configure and build the plugin and its tests in build/ (LAMMPS is fetched and built once into
# the cache MPS_CACHE_DIR, default ~/.cache/lammps-mps, unless LAMMPS_SOURCE_DIR is given).
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
bash "$here/tools/deps.sh"
args=()
[ -n "${LAMMPS_SOURCE_DIR:-}" ] && args+=(-D "LAMMPS_SOURCE_DIR=$LAMMPS_SOURCE_DIR")
[ -n "${LAMMPS_BINARY_DIR:-}" ] && args+=(-D "LAMMPS_BINARY_DIR=$LAMMPS_BINARY_DIR")
[ -n "${MPS_CACHE_DIR:-}" ] && args+=(-D "MPS_CACHE_DIR=$MPS_CACHE_DIR")
cmake -S "$here" -B "$here/build" "${args[@]}" >"$here/build.configure.log" 2>&1 \
  || { tail -40 "$here/build.configure.log"; exit 1; }
cmake --build "$here/build" -j "$(nproc)" 2>&1 | grep -E "error|warning|Built target" || true
test -f "$here/build/mpsplugin.so" || { echo "build: mpsplugin.so was not built"; exit 1; }
