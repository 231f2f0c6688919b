#!/usr/bin/env bash
# Launcher stress test: start many mpiruns at the same instant, as ctest -j does with its first
# tests, and require every one to succeed. Each launch goes through tools/isolate.sh (a private
# TMPDIR), as every MPI test of the suite does; see doc/testing.md.
#
# Usage: mpirun_stress.sh ISOLATE_SH MPIEXEC LMP DECK [ROUNDS] [LAUNCHES]
#   ROUNDS rounds (default 3) of LAUNCHES concurrent launches (default 24), 1 and 2 ranks
#   alternately, of `lmp -in DECK`; each round starts from a fresh, empty temporary base, so
#   the session directories are created by racing launchers, as on a fresh machine.
# MPS_ISOLATE=0 launches them all in one shared TMPDIR instead (the old behaviour), to measure
# how often the race hits without isolation.
set -uo pipefail
isolate=$(realpath "${1:?usage}") mpiexec=${2:?usage} lmp=${3:?usage} deck=${4:?usage}
rounds=${5:-3} launches=${6:-24}
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMP_NUM_THREADS=1

work=$(mktemp -d -t mps-stress.XXXXXX)
trap 'rm -rf -- "$work"' EXIT
deck=$(realpath "$deck")
failed=0 total=0 leftover=0
for r in $(seq 1 "$rounds"); do
  base="$work/base$r"
  mkdir -p "$base" "$work/run$r"
  pids=()
  for k in $(seq 1 "$launches"); do
    np=$(( (k % 2) + 1 ))
    dir="$work/run$r/$k"
    mkdir -p "$dir"
    (
      cd "$dir" || exit 2
      # MPS_ISOLATE_BASE: the private folders of this round live in the fresh base
      if [ "${MPS_ISOLATE:-1}" = 0 ]; then export TMPDIR=$base; fi
      MPS_ISOLATE_BASE=$base bash "$isolate" "$mpiexec" --oversubscribe -np "$np" "$lmp" \
        -in "$deck" -var src "$(dirname "$deck")" -log none -screen none </dev/null \
        >launch.log 2>&1
    ) &
    pids+=($!)
  done
  for k in "${!pids[@]}"; do
    total=$((total + 1))
    if ! wait "${pids[$k]}"; then
      failed=$((failed + 1))
      echo "mpirun_stress: round $r launch $((k + 1)) failed:"
      sed -n '1,12p' "$work/run$r/$((k + 1))/launch.log"
    fi
  done
  # isolated launches leave nothing behind in the base
  if [ "${MPS_ISOLATE:-1}" != 0 ] && [ -n "$(ls -A "$base")" ]; then
    echo "mpirun_stress: round $r left $(ls -A "$base" | head -3 | tr '\n' ' ') in $base"
    leftover=$((leftover + 1))
  fi
done
echo "mpirun_stress: $total launches in $rounds rounds, $failed failed, $leftover rounds left files"
[ "$failed" -eq 0 ] && [ "$leftover" -eq 0 ]
