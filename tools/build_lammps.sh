#!/usr/bin/env bash
# Configure and build LAMMPS with PLUGIN (and the peers' packages) in a cache folder outside the
# clone, keyed by version and options, so a second set-up reuses it.
# Usage: tools/build_lammps.sh LAMMPS_TREE CACHE_DIR   -> prints the build folder on stdout
# MPS_LAMMPS_SIZES=bigbig builds LAMMPS with 64-bit atom IDs (default smallbig), in a folder of
# its own (doc/testing.md: the suite with 64-bit IDs).
set -euo pipefail

tree=${1:?usage: build_lammps.sh LAMMPS_TREE CACHE_DIR}
cache=${2:?usage: build_lammps.sh LAMMPS_TREE CACHE_DIR}
jobs=${MPS_JOBS:-$(nproc)}

options=(
  -D CMAKE_BUILD_TYPE=Release
  -D BUILD_SHARED_LIBS=on
  -D BUILD_MPI=on
  -D BUILD_OMP=on
  -D FFT=FFTW3
  -D PKG_PLUGIN=on
  -D PKG_PERI=on
  -D PKG_MACHDYN=on
  -D DOWNLOAD_EIGEN3=no
  -D PKG_OPENMP=on
  -D LAMMPS_SIZES=${MPS_LAMMPS_SIZES:-smallbig}
  -D CMAKE_EXPORT_COMPILE_COMMANDS=on
)
version=$(sed -n 's/^#define LAMMPS_VERSION "\(.*\)"/\1/p' "$tree/src/version.h" | tr -d ' ')
key=$(printf '%s\n' "$version" "${options[@]}" "$(c++ --version | head -1)" "$(mpicxx --showme:version 2>&1 | head -1)" | sha256sum | cut -c1-12)
build="$cache/build-$version-$key"

if [ -x "$build/lmp" ] && [ -f "$build/.mps-build-ok" ]; then
  printf 'build_lammps: reusing the LAMMPS %s build in %s\n' "$version" "$build" >&2
  echo "$build"
  exit 0
fi
mkdir -p "$build"
printf 'build_lammps: configuring LAMMPS %s in %s\n' "$version" "$build" >&2
cmake -S "$tree/cmake" -B "$build" "${options[@]}" >"$build/configure.log" 2>&1 \
  || { tail -30 "$build/configure.log" >&2; exit 1; }
printf 'build_lammps: compiling LAMMPS with %s jobs, about %s on 2 cores (log: %s/build.log)\n' \
  "$jobs" "6 min" "$build" >&2
start=$SECONDS
source "$(dirname "$0")/progress.sh"
build_with_progress build_lammps "$build/build.log" cmake --build "$build" -j "$jobs" \
  || { tail -30 "$build/build.log" >&2; exit 1; }
touch "$build/.mps-build-ok"
printf 'build_lammps: LAMMPS %s built in %d min %02d s\n' "$version" $(((SECONDS - start) / 60)) \
  $(((SECONDS - start) % 60)) >&2
echo "$build"
