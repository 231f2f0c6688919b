#!/usr/bin/env bash
# Cost of the plugin at this checkout against a build of another commit, in one invocation:
# the rows of bench/cost (tensor elastic, tensor J2 Johnson-Cook, pairwise elastic, and the
# yielding pair: tensor elastic and J2 at 2000 1/s; N=30 block, 200 steps, 1 rank) and the
# paper's 2D scene (examples/coldspray/in.coldspray -var time T).
# Runs alternate old, new, old, new, ... REPS times, so that drift of the machine hits both;
# the table gives the median loop time of each and the ratio new/old.
#
# Usage: bench/cost/compare.sh --commit SHA [--new PLUGIN] [--reps R] [--time T] [--lmp PATH]
#        bench/cost/compare.sh --old PLUGIN [--new PLUGIN] ...
#   --commit SHA  build mpsplugin.so of that commit (git worktree, same LAMMPS as ./build); its
#                 runs read that commit's material files
#   --old PLUGIN  or take an old build as it is (--old-potentials DIR: the material files it
#                 reads, default potentials/ of this checkout)
#   --new PLUGIN  default: build/mpsplugin.so
#   --reps R      repeats of every run (default 5)
#   --time T      simulated time of the 2D scene (default 40e-6 s)
# Writes bench/cost/out/compare.md.
set -euo pipefail
HERE=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
ROOT=$(cd "$HERE/../.." && pwd)
OLD="" NEW=$ROOT/build/mpsplugin.so COMMIT="" REPS=5 TIME=40e-6 LMP_BIN=""
OLD_POT=$ROOT/potentials NEW_POT=$ROOT/potentials
while [ $# -gt 0 ]; do
  case $1 in
    --commit) COMMIT=$2; shift 2 ;;
    --old)    OLD=$2; shift 2 ;;
    --old-potentials) OLD_POT=$2; shift 2 ;;
    --new)    NEW=$2; shift 2 ;;
    --reps)   REPS=$2; shift 2 ;;
    --time)   TIME=$2; shift 2 ;;
    --lmp)    LMP_BIN=$2; shift 2 ;;
    -h|--help) sed -n '2,/^set -euo/p' "$0" | sed '$d; s/^# \{0,1\}//'; exit 0 ;;
    *) echo "compare.sh: unknown argument '$1' (see --help)" >&2; exit 2 ;;
  esac
done
source "$HERE/../lmp_binary.sh"
resolve_lmp
OUT=$HERE/out/compare
rm -rf "$OUT"; mkdir -p "$OUT"
if [ -n "$COMMIT" ]; then
  cache=$ROOT/build/CMakeCache.txt
  [ -f "$cache" ] || { echo "compare.sh: --commit needs ./build (the LAMMPS it was built with)" >&2; exit 2; }
  src=$(sed -n 's/^LAMMPS_SOURCE_DIR:PATH=//p' "$cache")
  bin=$(sed -n 's/^LAMMPS_BINARY_DIR:PATH=//p' "$cache")
  tree=$(mktemp -d -t mps-old.XXXXXX)
  trap 'git -C "$ROOT" worktree remove --force "$tree/src" >/dev/null 2>&1 || true; rm -rf "$tree"' EXIT
  git -C "$ROOT" worktree add --detach "$tree/src" "$COMMIT" >/dev/null
  echo "compare.sh: building $COMMIT" >&2
  cmake -S "$tree/src" -B "$tree/build" -D CMAKE_BUILD_TYPE=Release -D LAMMPS_SOURCE_DIR="$src" \
        -D LAMMPS_BINARY_DIR="$bin" >"$OUT/old-build.log" 2>&1
  cmake --build "$tree/build" --target mpsplugin -j "$(nproc)" >>"$OUT/old-build.log" 2>&1
  OLD=$tree/build/mpsplugin.so
  OLD_POT=$tree/src/potentials
fi
[ -f "$OLD" ] || { echo "compare.sh: give --commit SHA or --old PLUGIN" >&2; exit 2; }
[ -f "$NEW" ] || { echo "compare.sh: no new plugin $NEW" >&2; exit 2; }
OLD=$(absolute_path "$OLD"); NEW=$(absolute_path "$NEW")
export OMP_NUM_THREADS=1

ROWS=(mps_tensor mps_tensor_jc mps_pairwise mps_tensor_yield mps_tensor_jc_yield coldspray2d)
loop_time() { awk '/^Loop time of/ {t=$4} END {print t}' "$1"; }
run() { # run ROW PLUGIN LOG POTENTIALS
  if [ "$1" = coldspray2d ]; then
    # the scene of the recorded rows: total Lagrangian, fixed step (the deck's defaults before
    # 18 Dec 2026)
    (cd "$ROOT/examples/coldspray" && "$LMP_BIN" -in in.coldspray -var plugin "$2" \
       -var pot "$4" -var time "$TIME" -var update 0 -var adapt 0 -log "$3" -screen none \
       >/dev/null)
  else
    (cd "$HERE" && "$LMP_BIN" -in "in.$1" -var N 30 -var steps 200 -var plugin "$2" \
       -var pot "$4" -log "$3" -screen none >/dev/null)
  fi
}
for rep in $(seq 1 "$REPS"); do
  for row in "${ROWS[@]}"; do
    for which in old new; do
      plugin=$OLD pot=$OLD_POT
      [ $which = new ] && plugin=$NEW pot=$NEW_POT
      run "$row" "$plugin" "$OUT/log.$row.$which.$rep" "$pot"
      echo "[rep $rep] $row $which: $(loop_time "$OUT/log.$row.$which.$rep") s" >&2
    done
  done
done
median() { printf '%s\n' "$@" | sort -g | awk '{v[NR]=$1} END {print (NR % 2) ? v[(NR+1)/2] : (v[NR/2] + v[NR/2+1]) / 2}'; }
{
  echo "| row | old: median loop s | new: median loop s | new / old | old runs | new runs |"
  echo "|---|---|---|---|---|---|"
  for row in "${ROWS[@]}"; do
    o=() n=()
    for rep in $(seq 1 "$REPS"); do
      o+=("$(loop_time "$OUT/log.$row.old.$rep")"); n+=("$(loop_time "$OUT/log.$row.new.$rep")")
    done
    mo=$(median "${o[@]}"); mn=$(median "${n[@]}")
    printf '| %s | %.4g | %.4g | %.3f | %s | %s |\n' "$row" "$mo" "$mn" \
      "$(awk -v a="$mn" -v b="$mo" 'BEGIN {print a / b}')" "${o[*]}" "${n[*]}"
  done
  echo
  echo "old: ${COMMIT:-$OLD}; new: $NEW; $REPS repeats each, alternating; $(head -n 1 "$OUT/log.mps_tensor.old.1"); $(lscpu | sed -n 's/^Model name:[[:space:]]*//p' | head -n 1)"
} | tee "$OUT/compare.md"
