#!/usr/bin/env bash
# Axisymmetric solids against FE and against the plugin's own 3D runs, for doc/validation.md
# ("Axisymmetric solids") and bench/axisymmetric/results.md:
#   taylor   the bilinear Taylor bar (examples/taylor/in.taylor_axi -var case bilinear) at nr 4,
#            6, 8, 12, 16, 24, 32 rings per radius, and in 3D (in.taylor) at nr 4, 6, 8, 10; the
#            CalculiX CAX8 runs of bench/fe are the reference
#   jc       the Johnson-Cook copper bar at 225 m/s (-var case fast -var speed 225), axisymmetric
#            at nr 4, 6, 8, 10, 12, 16 and 3D at nr 4, 6, 8
#   threshold the bilinear bar at update 0.15 and 0.5 (0.3 is the default), axisymmetric at nr 8
#            and 12, 3D at nr 6 and 8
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
bench_setup "$@"
mkdir -p "$OUT/runs"
SPEEDS="400 500 600 700"

one() { # NAME DIR DECK lmp-args...: one run, unless its log ends with the deck's result line
  local name=$1 dir=$2 deck=$3; shift 3
  local d=$OUT/runs/$name
  [ -s "$d/log.lammps" ] && grep -q "^MPS \(taylor\|coldspray\)" "$d/log.lammps" && return 0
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
    for nr in 4 6 8 10; do one taylor3d_$nr taylor in.taylor -var case bilinear -var nr $nr; done
  fi
  if want jc; then
    for nr in 4 6 8 10 12 16; do
      one jc225_$nr taylor in.taylor_axi -var case fast -var speed 225 -var nr $nr
    done
    for nr in 4 6 8; do one jc225_3d_$nr taylor in.taylor -var case fast -var speed 225 -var nr $nr; done
  fi
  if want threshold; then
    for u in 0.15 0.5; do
      for nr in 8 12; do one taylor_${nr}_u$u taylor in.taylor_axi -var case bilinear -var nr $nr -var update $u; done
      for nr in 6 8; do one taylor3d_${nr}_u$u taylor in.taylor -var case bilinear -var nr $nr -var update $u; done
    done
  fi
  if want compare; then
    for n in 8 12 16; do
      for v in $SPEEDS; do
        one axi_n${n}_$v coldspray in.coldspray_axi -var case cu_cu -var d 25e-6 -var n $n -var v $v
        one 3d_n${n}_$v coldspray in.coldspray3d -var case cu_cu -var d 25e-6 -var n $n -var v $v
      done
    done
    # the 3D bracket at n = 16 (400 adheres): a bisection there costs about an hour
    one 3d_n16_370 coldspray in.coldspray3d -var case cu_cu -var d 25e-6 -var n 16 -var v 370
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
steps() { sed -n 's/^MPS   criterion .* time [0-9.]* ns, \([0-9]*\) steps/\1/p' "$1"; }
atoms() { sed -n 's/^Created \([0-9]*\) atoms/\1/p' "$1" | awk '{s += $1} END {print s}'; }
bar_row() { # NAME FORM NR L0(mm): a row of the bar tables, from either deck's result lines
  local d=$OUT/runs/$1 f=$OUT/runs/$1/log.lammps
  [ -s "$f" ] || return 0
  local line L R mean eps atoms upd
  line=$(grep -m1 '^MPS taylor\(_axi\)\? [a-z]* nr [0-9]*[ :]' "$f" || true)
  [ -n "$line" ] || { printf '| %s | %s | %s |\n' "$2" "$3" "$(grep -m1 '^ERROR' "$f" || echo 'no result')"; return 0; }
  L=$(echo "$line" | sed -n 's/.*: Lf \([0-9.]*\) mm.*/\1/p')
  R=$(echo "$line" | sed -n 's/.*, Rf \([0-9.]*\) mm.*/\1/p')
  [ -n "$L" ] || L=$(echo "$line" | sed -n 's/.*Lf\/L0 \([0-9.]*\) .*/\1/p' | awk -v l="$4" '{printf "%.3f", $1 * l}')
  [ -n "$R" ] || R=$(echo "$line" | sed -n 's/.*Rf\/R0 \([0-9.]*\) .*/\1/p' | awk -v r="$5" '{printf "%.3f", $1 * r}')
  mean=$(sed -n 's/^MPS taylor .*foot edge by azimuth: .*mean \([0-9.]*\) mm.*/\1/p' "$f")
  eps=$(echo "$line" | sed -n 's/.*max plastic strain \([0-9.]*\).*/\1/p')
  [ -n "$eps" ] || eps=$(grep -A1 '^ *Step' "$f" | tail -1 | awk '{print $6}')
  atoms=$(echo "$line" | sed -n 's/.*atoms \([0-9]*\).*/\1/p')
  upd=$(echo "$line" | sed -n 's/.*reference updates \([0-9]*\).*/\1/p')
  printf '| %s | %s | %s | %s | %s | %s | %s | %s | %s |\n' "$2" "$3" "$atoms" "$L" "$R" \
    "${mean:-$R}" "$eps" "$upd" "$(cat "$d/wall" 2>/dev/null)"
}

echo "## bilinear Taylor bar (CalculiX CAX8 at 4/6/8/10 elements: Lf 21.406/21.390/21.386/21.395 mm, Rf 7.099/7.152/7.181/7.198 mm; converged FE about 7.22 mm)"
echo "| form | nr | particles | Lf (mm) | Rf (mm), largest | Rf (mm), mean over azimuth | max eps_p | updates | wall (s) |"
echo "|---|---|---|---|---|---|---|---|---|"
for nr in 4 6 8 12 16 24 32; do bar_row taylor_$nr axi $nr 32.4 3.2; done
for nr in 4 6 8 10; do bar_row taylor3d_$nr 3D $nr 32.4 3.2; done
echo "## the update threshold (bilinear bar)"
echo "| form | nr, update | particles | Lf (mm) | Rf (mm), largest | Rf (mm), mean over azimuth | max eps_p | updates | wall (s) |"
echo "|---|---|---|---|---|---|---|---|---|"
for nr in 8 12; do
  for u in 0.15 0.3 0.5; do
    n=taylor_${nr}_u$u; [ $u = 0.3 ] && n=taylor_$nr
    bar_row $n axi "$nr, $u" 32.4 3.2
  done
done
for nr in 6 8; do
  for u in 0.15 0.3 0.5; do
    n=taylor3d_${nr}_u$u; [ $u = 0.3 ] && n=taylor3d_$nr
    bar_row $n 3D "$nr, $u" 32.4 3.2
  done
done
echo "## Johnson-Cook copper bar at 225 m/s (L0 34.5 mm, R0 3.9 mm)"
echo "| form | nr | particles | Lf (mm) | Rf (mm), largest | Rf (mm), mean over azimuth | max eps_p | updates | wall (s) |"
echo "|---|---|---|---|---|---|---|---|---|"
for nr in 4 6 8 10 12 16; do bar_row jc225_$nr axi $nr 34.5 3.9; done
for nr in 4 6 8; do bar_row jc225_3d_$nr 3D $nr 34.5 3.9; done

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
