#!/usr/bin/env bash
# Axisymmetric solids against FE and against the plugin's own 3D runs, for doc/validation.md
# ("Axisymmetric solids") and bench/axisymmetric/results.md:
#   taylor   the bilinear Taylor bar (examples/taylor/in.taylor_axi -var case bilinear) at nr 4,
#            6, 8, 12, 16, 24, 32 rings per radius; the CalculiX CAX8 runs of bench/fe and the
#            3D rows of doc/validation.md 6.3 are the references
#   jc       the Johnson-Cook copper bar at 225 m/s (-var case fast -var speed 225) at nr 4, 6, 8,
#            10, 12, 16 (3D: doc/validation.md 6.3)
#   compare  the 25 um Cu/Cu impact in axisymmetry (in.coldspray_axi) and in 3D (in.coldspray3d)
#            at n = 8, 12 and 16 and 400, 500, 600, 700 m/s (3D n = 16: 10-17 min a run)
#   vcrit    tools/vcrit.sh --axi bisections of Cu/Cu 25 um at n = 8, 12 (one run at a time,
#            beside the 3D brackets of bench/bonding) and n = 16, 32 (two side by side: the wall
#            time of a bisection on 2 cores)
#   cost     the axisymmetric impact at n = 32 and 64 at 600 m/s (n = 16 and the 3D runs are
#            those of compare): particles, steps, wall
# Usage: bench/axisymmetric/run.sh [--lmp PATH] [--plugin PATH] [--only GROUP]... [--report]
#   Every run is one rank; a run whose log is complete in out/runs/NAME/ is kept (delete it to
#   rerun), a bisection's table in out/NAME.txt likewise. --report prints the tables from what is
#   there. All groups: about 3 h on 2 cores, most of it the 3D runs at n = 16.
set -euo pipefail
HERE=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
REPO=$(cd "$HERE/../.." && pwd)
source "$REPO/bench/lmp_binary.sh"
OUT=$HERE/out
LMP_BIN=${LMP:-} PLUGIN=${MPS_PLUGIN:-} ONLY=() REPORT=0
while [ $# -gt 0 ]; do
  case $1 in
    --lmp) LMP_BIN=$2; shift 2 ;;
    --plugin) PLUGIN=$2; shift 2 ;;
    --only) ONLY+=("$2"); shift 2 ;;
    --report) REPORT=1; shift ;;
    -h|--help) sed -n '2,/^set -euo/p' "$0" | sed '$d; s/^# \{0,1\}//'; exit 0 ;;
    *) echo "axisymmetric/run.sh: unknown option '$1' (see --help)" >&2; exit 2 ;;
  esac
done
resolve_lmp
resolve_plugin
mpi_env
mkdir -p "$OUT/runs"
want() { [ ${#ONLY[@]} -eq 0 ] || [[ " ${ONLY[*]} " == *" $1 "* ]]; }
SPEEDS="400 500 600 700"

one() { # NAME DIR DECK lmp-args...: one run, unless its log ends with the deck's result line
  local name=$1 dir=$2 deck=$3; shift 3
  local d=$OUT/runs/$name
  [ -s "$d/log.lammps" ] && grep -q "^MPS \(taylor_axi\|coldspray\)" "$d/log.lammps" && return 0
  mkdir -p "$d"
  cp "$REPO/examples/$dir/$deck" "$d/deck"
  (cd "$d" && /usr/bin/time -f "%e" -o wall "$LMP_BIN" -in deck -var src "$REPO/examples/$dir" \
     -var plugin "$PLUGIN" "$@" -log log.lammps -screen none) || true
}
vc() { # NAME JOBS vcrit-args...: one bisection, unless its table is there
  local name=$1 jobs=$2; shift 2
  [ -s "$OUT/$name.txt" ] && grep -q "^simulated V_crit" "$OUT/$name.txt" && return 0
  local t0=$SECONDS
  bash "$REPO/tools/vcrit.sh" --axi --jobs "$jobs" --lmp "$LMP_BIN" --plugin "$PLUGIN" "$@" \
    > "$OUT/$name.txt" 2>&1 || true
  echo "wall: $((SECONDS - t0)) s for the bisection, $jobs run(s) side by side" >> "$OUT/$name.txt"
}

if [ $REPORT -eq 0 ]; then
  if want taylor; then
    for nr in 4 6 8 12 16 24 32; do one taylor_$nr taylor in.taylor_axi -var case bilinear -var nr $nr; done
  fi
  if want jc; then
    for nr in 4 6 8 10 12 16; do
      one jc225_$nr taylor in.taylor_axi -var case fast -var speed 225 -var nr $nr
    done
  fi
  if want compare; then
    for n in 8 12 16; do
      for v in $SPEEDS; do
        one axi_n${n}_$v coldspray in.coldspray_axi -var case cu_cu -var d 25e-6 -var n $n -var v $v
        one 3d_n${n}_$v coldspray in.coldspray3d -var case cu_cu -var d 25e-6 -var n $n -var v $v
      done
    done
  fi
  if want vcrit; then
    vc vcrit_axi_n8 1 --case cu_cu --lo 300 --hi 800 --tol 20 -- -var d 25e-6 -var n 8
    vc vcrit_axi_n12 1 --case cu_cu --lo 300 --hi 800 --tol 20 -- -var d 25e-6 -var n 12
    vc vcrit_axi_n16 2 --case cu_cu --lo 300 --hi 800 --tol 20 -- -var d 25e-6 -var n 16
    vc vcrit_axi_n32 2 --case cu_cu --lo 300 --hi 800 --tol 20 -- -var d 25e-6 -var n 32
  fi
  if want cost; then
    for n in 32 64; do one axi_n${n}_600 coldspray in.coldspray_axi -var case cu_cu -var d 25e-6 -var n $n -var v 600; done
  fi
fi

# the tables, from the logs
field() { sed -n "$2" "$1" | head -1; }
taylor_row() { # LOG: Lf Rf eps_p atoms updates
  sed -n 's/^MPS taylor_axi [a-z]* nr [0-9]*[^:]*: Lf \([0-9.]*\) mm[^R]*Rf \([0-9.]*\) mm.*max plastic strain \([0-9.]*\), atoms \([0-9]*\).*reference updates \([0-9]*\).*/\1 \2 \3 \4 \5/p' "$1"
}
steps() { sed -n 's/^MPS   criterion .* time [0-9.]* ns, \([0-9]*\) steps/\1/p' "$1"; }
atoms() { sed -n 's/^Created \([0-9]*\) atoms/\1/p' "$1" | awk '{s += $1} END {print s}'; }

echo "## bilinear Taylor bar, axisymmetric (FE CAX8 at 4/6/8/10 elements: Lf 21.406/21.390/21.386/21.395 mm, Rf 7.099/7.152/7.181/7.198 mm)"
echo "| nr | particles | Lf (mm) | Rf (mm) | Rf against 7.22 mm | max eps_p | updates | wall (s) |"
echo "|---|---|---|---|---|---|---|---|"
for nr in 4 6 8 12 16 24 32; do
  f=$OUT/runs/taylor_$nr/log.lammps
  [ -s "$f" ] || continue
  read -r L R e a u <<< "$(taylor_row "$f")" || true
  [ -n "${R:-}" ] || continue
  printf '| %s | %s | %s | %s | %+.2f %% | %s | %s | %s |\n' $nr $a $L $R \
    "$(echo "100 * ($R - 7.22) / 7.22" | bc -l)" $e $u "$(cat "$OUT/runs/taylor_$nr/wall")"
done

echo "## Johnson-Cook copper bar at 225 m/s, axisymmetric"
echo "| nr | particles | Lf (mm) | Rf (mm) | largest radius (R0) | max eps_p | wall (s) |"
echo "|---|---|---|---|---|---|---|"
for nr in 4 6 8 10 12 16; do
  f=$OUT/runs/jc225_$nr/log.lammps
  [ -s "$f" ] || continue
  line=$(grep '^MPS taylor_axi fast' "$f" || true)
  [ -n "$line" ] || continue
  printf '| %s | %s | %s | %s | %s | %s | %s |\n' $nr \
    "$(echo "$line" | sed -n 's/.*atoms \([0-9]*\).*/\1/p')" \
    "$(echo "$line" | sed -n 's/.*: Lf \([0-9.]*\) mm.*/\1/p')" \
    "$(echo "$line" | sed -n 's/.*Rf \([0-9.]*\) mm.*/\1/p')" \
    "$(echo "$line" | sed -n 's/.*max radius \([0-9.]*\) R0.*/\1/p')" \
    "$(echo "$line" | sed -n 's/.*max plastic strain \([0-9.]*\).*/\1/p')" "$(cat "$OUT/runs/jc225_$nr/wall")"
done

echo "## Cu/Cu 25 um: axisymmetric (axi) against 3D"
echo "| n | v (m/s) | form | outcome | COR | flattening | crater (um) | eps_p particle/substrate | T_max particle/substrate (K) | particles | steps | wall (s) |"
echo "|---|---|---|---|---|---|---|---|---|---|---|---|"
for n in 8 12 16 32 64; do
  for v in $SPEEDS; do
    for form in axi 3d; do
      f=$OUT/runs/${form}_n${n}_$v/log.lammps
      [ -s "$f" ] && grep -q '^MPS coldspray' "$f" || continue
      printf '| %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s |\n' $n $v $form \
        "$(field "$f" 's/^MPS coldspray[^:]*: \(rebounded\|adhered\) .*/\1/p')" \
        "$(field "$f" 's/^MPS   coefficient of restitution //p')" \
        "$(field "$f" 's/.*flattening ratio \([0-9.]*\)).*/\1/p')" \
        "$(field "$f" 's/.*crater depth \([-0-9.]*\) um.*/\1/p')" \
        "$(field "$f" 's/^MPS   max plastic strain particle \([0-9.]*\) substrate \([0-9.]*\);.*/\1 \/ \2/p')" \
        "$(field "$f" 's/.*max temperature particle \([0-9.]*\) K substrate \([0-9.]*\) K/\1 \/ \2/p')" \
        "$(atoms "$f")" "$(steps "$f")" "$(cat "$OUT/runs/${form}_n${n}_$v/wall")"
    done
  done
done

echo "## critical velocities (tools/vcrit.sh --axi; 3D, bench/bonding: n 8 560-583, n 12 451-464 m/s)"
for f in "$OUT"/vcrit_*.txt; do
  [ -e "$f" ] || continue
  printf '%-14s %s; %s; %s\n' "$(basename "$f" .txt)" \
    "$(sed -n 's/^simulated V_crit ([a-z_]*): //p' "$f")" \
    "$(sed -n 's/^cost: \([0-9]*\) runs, \([0-9]*\) core-seconds.*/\1 runs, \2 core-seconds/p' "$f")" \
    "$(sed -n 's/^wall: //p' "$f")"
done
