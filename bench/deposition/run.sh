#!/usr/bin/env bash
# Coating build-up: examples/deposition/in.deposition, a stream of copper particles
# (d 20 um, diameters 16/20/24 um, 650 +- 100 m/s, one every 20 ns) onto a copper substrate.
#   skip     a stream of 15 particles (n 6, footprint 5 d) with free_flight skip and compute, one
#            rank each, side by side: wall time, pair time, the outcome of both
#   flight   the same pair with the insertion band 20 d above the substrate (a longer flight)
#   ranks    the same stream (skip) on 2 ranks without balancing, with fix balance rcb (by
#            particle count) and rcb weighted by time: wall time, and whether the final dumps
#            agree with the 1-rank run to the bit
#   coating  the 100-particle stream on 2 ranks with pictures, and tools/coating_report.sh
# Usage: bench/deposition/run.sh [--lmp PATH] [--plugin PATH] [--coating PATH] [--only GROUP]...
#   (default: all; about 45 minutes on 2 cores). Each run writes out/NAME/ (kept: delete it to
#   rerun); --report prints the table from what is there.
set -euo pipefail
HERE=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
REPO=$(cd "$HERE/../.." && pwd)
source "$REPO/bench/lmp_binary.sh"
OUT=$HERE/out
LMP_BIN=${LMP:-} PLUGIN=${MPS_PLUGIN:-} ONLY=() REPORT=0 COATING=${MPS_COATING:-}
while [ $# -gt 0 ]; do
  case $1 in
    --lmp) LMP_BIN=$2; shift 2 ;;
    --plugin) PLUGIN=$2; shift 2 ;;
    --coating) COATING=$2; shift 2 ;;
    --only) ONLY+=("$2"); shift 2 ;;
    --report) REPORT=1; shift ;;
    -h|--help) sed -n '2,/^set -euo/p' "$0" | sed '$d; s/^# \{0,1\}//'; exit 0 ;;
    *) echo "deposition/run.sh: unknown option '$1' (see --help)" >&2; exit 2 ;;
  esac
done
resolve_lmp
resolve_plugin
mpi_env
mkdir -p "$OUT"
want() { [ ${#ONLY[@]} -eq 0 ] || [[ " ${ONLY[*]} " == *" $1 "* ]]; }
STREAM=(-var count 15 -var n 6 -var footprint 5)

run() { # NAME NP lmp-args...: one run, unless its log ends with the deck's summary
  local name=$1 np=$2; shift 2
  local d=$OUT/$name
  [ -s "$d/log.lammps" ] && grep -q "^MPS deposition:" "$d/log.lammps" && return 0
  mkdir -p "$d"
  cp "$REPO/examples/deposition/in.deposition" "$d/deck"
  (cd "$d" && /usr/bin/time -f "%e" -o wall mpirun -np "$np" "$LMP_BIN" -in deck \
     -var src "$REPO/examples/deposition" -var plugin "$PLUGIN" "$@" -log log.lammps \
     -screen none) || true
}

if [ $REPORT -eq 0 ]; then
  if want skip; then
    run stream15_skip 1 "${STREAM[@]}" -var skip skip -var balance no &
    run stream15_compute 1 "${STREAM[@]}" -var skip compute -var balance no
    wait
  fi
  if want flight; then # a longer flight: the band 20 d above the substrate
    run stream15_high_skip 1 "${STREAM[@]}" -var height 20 -var skip skip -var balance no &
    run stream15_high_compute 1 "${STREAM[@]}" -var height 20 -var skip compute -var balance no
    wait
  fi
  if want ranks; then
    run stream15_np2 2 "${STREAM[@]}" -var balance no
    run stream15_np2_rcb 2 "${STREAM[@]}" -var balance rcb
    run stream15_np2_time 2 "${STREAM[@]}" -var balance time
  fi
  if want coating; then
    run coating100 2 -var count 100 -var n 6 -var footprint 5 -var images yes
    [ -s "$OUT/coating100/deposition.dump" ] && (cd "$OUT/coating100" &&
      MPS_COATING=$COATING bash "$REPO/tools/coating_report.sh" deposition > report.txt) || true
  fi
fi

# the table: wall time, the share of the time in the pair style, the particle-steps asleep, the
# outcome
pair_share() { sed -n 's/^Pair *| [^|]*| [^|]*| [^|]*| [^|]*| *\([0-9.]*\).*/\1/p' "$1" | awk '{s += $1; n++} END {if (n) printf "%.1f", s / n}'; }
asleep() { # the mean over thermo lines of the bodies asleep (c_cpair[5], the substrate too while
           # untouched) and of the particles present (v_present)
  awk '/^ *Step/ {for (k = 1; k <= NF; k++) {if ($k == "c_cpair[5]") a = k; if ($k == "v_present") p = k}; on = 1; next}
       on && /^ *[0-9]/ && NF >= p {s += $a; q += $p; n++}
       /^Loop/ {on = 0} END {if (n) printf "%.2f of %.1f", s / n, q / n}' "$1"
}
echo "| run | ranks | wall (s) | pair share of the loop (%) | bodies asleep of particles present (means) | outcome |"
echo "|---|---|---|---|---|---|"
for d in "$OUT"/*/; do
  [ -s "$d/log.lammps" ] || continue
  name=$(basename "$d")
  np=$(sed -n 's/^  \([0-9]*\) by \([0-9]*\) by \([0-9]*\) MPI processor grid/\1*\2*\3/p; s/^  .*tiled.*\([0-9]\) procs.*/\1/p' "$d/log.lammps" | head -1)
  printf '| %s | %s | %s | %s | %s | %s |\n' "$name" "$(( ${np:-1} ))" "$(cat "$d/wall" 2>/dev/null)" \
    "$(pair_share "$d/log.lammps")" "$(asleep "$d/log.lammps")" \
    "$(sed -n 's/^MPS deposition: .*: \(inserted .*\)/\1/p' "$d/log.lammps")"
done
if [ -s "$OUT/stream15_np2/deposition.dump" ] && [ -s "$OUT/stream15_skip/deposition.dump" ]; then
  for other in stream15_np2 stream15_np2_rcb stream15_np2_time; do
    [ -s "$OUT/$other/deposition.dump" ] || continue
    cmp -s "$OUT/stream15_skip/deposition.dump" "$OUT/$other/deposition.dump" \
      && echo "$other: final dump identical to stream15_skip (1 rank), byte for byte" \
      || echo "$other: dump differs from stream15_skip (1 rank)"
  done
fi
[ -s "$OUT/coating100/report.txt" ] && { echo "## coating100"; cat "$OUT/coating100/report.txt"; }
exit 0
