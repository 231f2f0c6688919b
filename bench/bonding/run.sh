#!/usr/bin/env bash
# Predicted bonding: the critical velocities of the 3D real-size impact
# (examples/coldspray/in.coldspray3d) by tools/vcrit.sh, for the tables of doc/coldspray.md
# ("Predicting bonding") and bench/bonding/results.md:
#   pairs       Cu/Cu, Al/Al, Ni/Ni, Ti/Ti (JC), 316L/316L at 25 um, n = 8, criterion instability
#   resolution  Cu/Cu and Ti/Ti (JC) at n = 12 (n = 8: pairs)
#   size        Cu/Cu at 10, 25, 50 um (n = 8, conduction on)
#   criteria    strain 2.0 and temperature 0.12 (each constant set once, on Cu/Cu n = 8: the
#               largest particle plastic strain and homologous temperature of the instability
#               runs at their critical velocity) on Cu/Cu n = 8 and 12, Ti/Ti (JC), Ni/Ni and
#               Al/Al n = 8; temperature 0.10 on Cu/Cu and Ti/Ti (JC) n = 8
#   n16         Cu/Cu at n = 16, temperature 0.12, at 580, 630 and 700 m/s (runs, not a bisection;
#               about 17 min each beside another run)
#   restitution Cu/Cu at 100, 200, 300, 400 m/s (n = 8; with the rebounds of the bisections)
#   2d          the paper's scaled 20 mm scene with CP-Ti (JC), conduction and instability at
#               100, 600, 1000, 1500 m/s
# Usage: bench/bonding/run.sh [--lmp PATH] [--plugin PATH] [--only GROUP]...
#   GROUP: pairs, resolution, size, criteria, restitution, n16, 2d (default: all, about 3 h on
#   2 cores; a bisection at n = 12 is 15-35 min). Each bisection writes out/NAME.txt (kept:
#   delete it to rerun), each single run out/runs/NAME/ (out/single/ holds the result lines of
#   the n = 16 runs of 18 Dec 2026); --report prints the tables from what is there.
set -euo pipefail
HERE=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
REPO=$(cd "$HERE/../.." && pwd)
source "$REPO/bench/lmp_binary.sh"
OUT=$HERE/out
bench_setup "$@"
mkdir -p "$OUT"

vc() { # NAME vcrit-args...: one bisection, unless its table is there
  local name=$1; shift
  [ -s "$OUT/$name.txt" ] && grep -q "^simulated V_crit" "$OUT/$name.txt" && return 0
  bash "$REPO/tools/vcrit.sh" --3d --lmp "$LMP_BIN" --plugin "$PLUGIN" "$@" > "$OUT/$name.txt" 2>&1 || true
}
one() { # NAME DECK lmp-args...: one run, unless its log is there
  local name=$1 deck=$2; shift 2
  local d=$OUT/runs/$name
  [ -s "$d/log.lammps" ] && grep -q "^MPS .*: \(rebounded\|adhered\)" "$d/log.lammps" && return 0
  mkdir -p "$d"
  cp "$REPO/examples/coldspray/$deck" "$d/deck"
  (cd "$d" && /usr/bin/time -f "%e" -o wall "$LMP_BIN" -in deck -var src "$REPO/examples/coldspray" \
     -var plugin "$PLUGIN" "$@" -log log.lammps -screen none) || true
}

if [ $REPORT -eq 0 ]; then
  if want pairs; then
    vc cu_n8 --case cu_cu --lo 450 --hi 650 -- -var d 25e-6 -var n 8
    vc tijc_n8 --case tijc_tijc --lo 800 --hi 1150 -- -var d 25e-6 -var n 8
    vc ni_n8 --case ni_ni --lo 400 --hi 1200 -- -var d 25e-6 -var n 8
    vc ss_n8 --case ss_ss --lo 400 --hi 1200 -- -var d 25e-6 -var n 8
    vc al_n8 --case al_al --lo 25 --hi 200 -- -var d 25e-6 -var n 8
  fi
  if want resolution; then
    vc cu_n12 --case cu_cu --lo 400 --hi 750 -- -var d 25e-6 -var n 12
    vc tijc_n12 --case tijc_tijc --lo 700 --hi 1200 -- -var d 25e-6 -var n 12
  fi
  if want size; then
    vc cu10_n8 --case cu_cu --lo 400 --hi 1100 -- -var d 10e-6 -var n 8
    vc cu50_n8 --case cu_cu --lo 300 --hi 900 -- -var d 50e-6 -var n 8
  fi
  if want criteria; then
    for crit in "strain 2.0" "temperature 0.12"; do
      set -- $crit
      vc $1_cu_n8 --case cu_cu --lo 400 --hi 800 -- -var d 25e-6 -var n 8 -var criterion $1 -var bond $2
      vc $1_tijc_n8 --case tijc_tijc --lo 300 --hi 1400 -- -var d 25e-6 -var n 8 -var criterion $1 -var bond $2
      vc $1_cu_n12 --case cu_cu --lo 300 --hi 900 -- -var d 25e-6 -var n 12 -var criterion $1 -var bond $2
      vc $1_ni_n8 --case ni_ni --lo 300 --hi 1400 -- -var d 25e-6 -var n 8 -var criterion $1 -var bond $2
      vc $1_al_n8 --case al_al --lo 100 --hi 1200 -- -var d 25e-6 -var n 8 -var criterion $1 -var bond $2
    done
    # the temperature rule's constant lowered to put copper in its band: titanium then falls below
    for c in cu_cu:cu:450:700 tijc_tijc:tijc:400:700; do
      IFS=: read -r case tag lo hi <<< "$c"
      vc temperature010_${tag}_n8 --case $case --lo $lo --hi $hi --tol 20 -- -var d 25e-6 -var n 8 \
        -var criterion temperature -var bond 0.10
    done
  fi
  if want restitution; then
    for v in 100 200 300 400; do one cor_$v in.coldspray3d -var case cu_cu -var v $v -var d 25e-6 -var n 8; done
  fi
  if want n16; then
    for v in 580 630 700; do
      one n16_temperature_$v in.coldspray3d -var case cu_cu -var v $v -var d 25e-6 -var n 16 \
        -var criterion temperature -var bond 0.12
    done
  fi
  if want 2d; then
    for v in 100 600 1000 1500; do one ti2d_jc_$v in.coldspray -var case tijc_tijc -var v $v; done
  fi
fi

# the tables
echo "## critical velocities (tools/vcrit.sh --3d; bracket, runs, core-seconds)"
printf '| %-18s | %-22s | %-9s | %s |\n' run bracket eq.7 cost
for f in "$OUT"/*.txt; do
  [ -e "$f" ] || continue
  b=$(sed -n 's/^simulated V_crit ([a-z_]*): between \([0-9]*\) and \([0-9]*\) m\/s.*/\1-\2 m\/s/p' "$f")
  e=$(sed -n 's/^eq. 7: .* V_crit \([0-9.]*\) m\/s/\1/p' "$f")
  c=$(sed -n 's/^cost: \([0-9]*\) runs, \([0-9]*\) core-seconds.*/\1 runs, \2 s/p' "$f")
  printf '| %-18s | %-22s | %-9s | %s |\n' "$(basename "$f" .txt)" "${b:-$(tail -1 "$f")}" "$e" "$c"
done
echo "## single runs (outcome, COR, largest plastic strain and temperature, wall)"
for d in "$OUT"/runs/*/; do
  [ -e "$d/log.lammps" ] || continue
  printf '%-14s %s | %s | %s | %s s\n' "$(basename "$d")" \
    "$(sed -n 's/^MPS [^:]*: \(rebounded\|adhered\) (particle v[yz] \([-0-9.]*\) m\/s.*/\1, v \2/p' "$d/log.lammps")" \
    "$(sed -n 's/^MPS   coefficient of restitution //p' "$d/log.lammps")" \
    "$(sed -n 's/^MPS   max plastic strain \(.*\)/\1/p' "$d/log.lammps" | head -1)" "$(cat "$d/wall" 2>/dev/null)"
done
