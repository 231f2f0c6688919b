#!/usr/bin/env bash
# Configure and build the plugin and its tests in build/, saying what it does at each step.
# LAMMPS is fetched and built once into the cache MPS_CACHE_DIR (default ~/.cache/lammps-mps),
# unless LAMMPS_SOURCE_DIR (and LAMMPS_BINARY_DIR) name a LAMMPS of your own.
#   MPS_LAMMPS_VERSION  4Feb2025 (default) or 4Jul2026: the release to fetch and build
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
version=${MPS_LAMMPS_VERSION:-4Feb2025}
cache=${MPS_CACHE_DIR:-$HOME/.cache/lammps-mps}
say() { printf 'build: %s\n' "$*"; }
start=$SECONDS

say "[1/4] Debian packages"
bash "$here/tools/deps.sh"

if [ -z "${LAMMPS_SOURCE_DIR:-}" ]; then
  say "[2/4] LAMMPS $version source (cache: $cache)"
  tree=$(bash "$here/tools/fetch_lammps.sh" "$cache" "$version")
  LAMMPS_SOURCE_DIR=$tree/src
else
  say "[2/4] LAMMPS source: $LAMMPS_SOURCE_DIR (given)"
fi
if [ -z "${LAMMPS_BINARY_DIR:-}" ]; then
  say "[3/4] LAMMPS build with PLUGIN, MPI, OpenMP, PERI, MACHDYN"
  LAMMPS_BINARY_DIR=$(bash "$here/tools/build_lammps.sh" "$(dirname "$LAMMPS_SOURCE_DIR")" "$cache")
else
  say "[3/4] LAMMPS build: $LAMMPS_BINARY_DIR (given)"
fi

say "[4/4] plugin and tests in $here/build (log: build/build.log)"
mkdir -p "$here/build"
cmake -S "$here" -B "$here/build" -D "LAMMPS_SOURCE_DIR=$LAMMPS_SOURCE_DIR" \
  -D "LAMMPS_BINARY_DIR=$LAMMPS_BINARY_DIR" -D "MPS_CACHE_DIR=$cache" \
  -D "MPS_LAMMPS_VERSION=$version" >"$here/build/configure.log" 2>&1 \
  || { tail -40 "$here/build/configure.log"; say "configure failed (log: build/configure.log)"; exit 1; }
source "$here/tools/progress.sh"
if ! build_with_progress build "$here/build/build.log" cmake --build "$here/build" -j "$(nproc)"; then
  grep -E "error|Error" "$here/build/build.log" | head -40
  say "compiling failed (log: build/build.log)"
  exit 1
fi
warnings=$(grep -c "warning:" "$here/build/build.log" || true)
[ "$warnings" -eq 0 ] || grep -E "warning:" "$here/build/build.log" | head -20
test -f "$here/build/mpsplugin.so" || { say "mpsplugin.so was not built"; exit 1; }
lammps=$(sed -n 's/^-- LAMMPS \(.*\): .*/\1/p' "$here/build/configure.log" | head -1)
say "done in $((SECONDS - start)) s: build/mpsplugin.so for LAMMPS $lammps, $warnings compiler warnings"
