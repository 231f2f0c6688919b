#!/usr/bin/env bash
# Critical velocity of a material pair by simulation: bisection on the outcome (rebounded or
# adhered) of a cold-spray deck, two impact speeds per round run side by side (one rank each),
# with the paper's eq. 7 (Schmidt et al. 2006) from the material file beside it:
#   V_crit = sqrt(F1 4 sigma_TS (1 - (T_i - T_R)/(T_m - T_R)) / rho + F2 c_p (T_m - T_i)),
#   F1 = 1.2, F2 = 0.3, T_R the material's reference temperature, T_i the particle's initial
#   temperature (-var Tp T of the axisymmetric deck; else T_R).
# Usage: tools/vcrit.sh [--3d | --axi] [--case CASE] [--lo 100] [--hi 1000] [--tol 25] [--jobs 2]
#                       [--scan K] [--lmp PATH] [--plugin PATH] [-- extra lmp -var pairs]
#   --scan K: first run K speeds evenly spaced from lo to hi, then bisect between the fastest
#     rebound below the slowest adhesion and that adhesion (the lower edge, where the outcome
#     is not monotonic in the speed: a band that adheres below one that rebounds).
# The end says whether the outcomes of all runs were monotonic in the speed, and if not, which
# rebounds lie above which adhesion: the bracket is then one edge of several.
#   2D (examples/coldspray/in.coldspray, the paper's 20 mm scenes): cases ti_ti, cu_cu, cu_steel;
#     the runs are total Lagrangian with the deck's fixed step (-var update 0 -var adapt 0), the
#     path the bonding strains of doc/coldspray.md were calibrated on.
#   --3d (examples/coldspray/in.coldspray3d, real size): cases cu_cu, al_al, ni_ni, tijc_tijc,
#     ss_ss, ti_ti, on the deck's defaults (updated reference, fix mps/dt, conduction, the
#     instability criterion); e.g. -- -var d 25e-6 -var n 12, or -- -var criterion strain
#     -var bond 0.3.
#   --axi (examples/coldspray/in.coldspray_axi, the same cases and defaults in axisymmetry: the
#     section of the sphere, n particles across its diameter, default 32); e.g. -- -var d 25e-6
#     -var n 32.
# Every run prints its outcome, coefficient of restitution, bonded pairs, the particles past
# adiabatic shear instability, the largest plastic strain and temperature, and its wall time;
# the end prints the bracket, the runs at its two ends, and the cost (wall and core seconds).
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
case='' lo=100 hi=1000 tol=25 jobs=2 three=no axi=no scan=0
lmp=${LMP:-$(sed -n 's/^LAMMPS_EXECUTABLE:FILEPATH=//p' "$here/build/CMakeCache.txt" 2>/dev/null || true)}
plugin=$here/build/mpsplugin.so
extra=()
while [ $# -gt 0 ]; do
  case $1 in
    --3d) three=yes; shift; continue ;;
    --axi) axi=yes; shift; continue ;;
    --case) case=$2 ;;
    --lo) lo=$2 ;;
    --hi) hi=$2 ;;
    --tol) tol=$2 ;;
    --jobs) jobs=$2 ;;
    --scan) scan=$2 ;;
    --lmp) lmp=$2 ;;
    --plugin) plugin=$2 ;;
    --) shift; extra=("$@"); break ;;
    *) echo "vcrit: unknown option $1" >&2; exit 2 ;;
  esac
  shift 2
done
[ -x "$lmp" ] || { echo "vcrit: no lmp (build first, or --lmp PATH)" >&2; exit 2; }
if [ $three = yes ]; then
  deck=$here/examples/coldspray/in.coldspray3d tag=coldspray3d pins=()
  case=${case:-cu_cu}
elif [ $axi = yes ]; then
  deck=$here/examples/coldspray/in.coldspray_axi tag=coldspray_axi pins=()
  case=${case:-cu_cu}
else
  deck=$here/examples/coldspray/in.coldspray tag=coldspray pins=(-var update 0 -var adapt 0)
  case=${case:-ti_ti}
fi
case $case in
  ti_ti) pfile=titanium.mps pmat=Ti_grade2 ;;
  cu_cu | cu_steel) pfile=copper.mps pmat=Cu_OFHC ;;
  al_al) pfile=aluminium.mps pmat=Al_1100 ;;
  ni_ni) pfile=nickel.mps pmat=Ni_200 ;;
  tijc_tijc) pfile=titanium_cp.mps pmat=Ti_grade2_jc ;;
  ss_ss) pfile=stainless_316L.mps pmat=SS_316L ;;
  *) echo "vcrit: unknown case $case" >&2; exit 2 ;;
esac
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMP_NUM_THREADS=1
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

# eq. 7 from the particle's material block, at the particle's initial temperature (-var Tp T,
# else the material's reference temperature)
Tp=0
for ((k = 0; k + 2 < ${#extra[@]}; k++)); do
  [ "${extra[k]}" = -var ] && [ "${extra[k + 1]}" = Tp ] && Tp=${extra[k + 2]}
done
awk -v mat="$pmat" -v Tp="$Tp" '
  $1 == "material" { inside = ($2 == mat) }
  inside && $1 == "density" { rho = $2 } inside && $1 == "specific_heat" { cp = $2 }
  inside && $1 == "melting_temperature" { Tm = $2 } inside && $1 == "tensile_strength" { ts = $2 }
  inside && $1 == "reference_temperature" { Tr = $2 }
  END {
    Ti = Tp > 0 ? Tp : Tr; mech = 1.2 * 4 * ts * (1 - (Ti - Tr) / (Tm - Tr)) / rho; therm = 0.3 * cp * (Tm - Ti)
    printf "eq. 7 (%s): sigma_TS %.4g Pa, rho %.4g kg/m3, c_p %.4g J/(kg K), T_m %.4g K, T_R %.4g K, T_i %.4g K\n", mat, ts, rho, cp, Tm, Tr, Ti
    printf "eq. 7: mechanical term %.1f m/s, thermal term %.1f m/s, V_crit %.1f m/s\n", sqrt(mech), sqrt(therm), sqrt(mech + therm)
  }' "$here/potentials/$pfile"
echo "deck: ${deck#"$here"/} -var case $case ${pins[*]} ${extra[*]}"
# runs read a copy: LAMMPS reads a deck as it goes, so an edit during the bisection cannot reach it
cp "$deck" "$work/deck"

run() { # speed: runs the deck in its own folder, leaves log.lammps and wall
  local v=$1 d="$work/v$1" t0 t1
  mkdir -p "$d"
  t0=$(date +%s.%N)
  (cd "$d" && "$lmp" -in "$work/deck" -var src "$(dirname "$deck")" -var plugin "$plugin" \
     -var case "$case" -var v "$v" "${pins[@]}" "${extra[@]}" -log log.lammps -screen none \
     </dev/null >/dev/null 2>&1) || true
  t1=$(date +%s.%N)
  echo "$t0 $t1" | awk '{printf "%.1f\n", $2 - $1}' > "$d/wall"
}
outcome() { # speed -> rebounded|adhered|error
  local o
  o=$(sed -n "s/^MPS $tag [^:]*: \(rebounded\|adhered\) (.*/\1/p" "$work/v$1/log.lammps" 2>/dev/null)
  echo "${o:-error}"
}
report() { # speed: one line of diagnostics
  local log="$work/v$1/log.lammps"
  awk -v v="$1" -v o="$(outcome "$1")" -v wall="$(cat "$work/v$1/wall")" '
    /^MPS .*: (rebounded|adhered) \(/ { match($0, /[0-9.]+ bonded/); b = substr($0, RSTART, RLENGTH - 7) }
    /^MPS   coefficient of restitution/ { cor = $NF }
    /^MPS   max plastic strain/ { ep = $6; es = $8; sub(/;/, "", es); Tp = $12; Ts = $15 }
    /^MPS   criterion/ { match($0, /: [0-9]+ particle and [0-9]+ substrate/); s = substr($0, RSTART + 2, RLENGTH - 2); split(s, q, " "); up = q[1]; us = q[4] }
    END { printf "%8s  %-9s  %7s  %7s  %6s/%-6s  %6s/%-6s  %6s/%-6s  %7s\n", v, o, cor, b, ep, es, Tp, Ts, up, us, wall }' "$log"
}
header() {
  printf '%8s  %-9s  %7s  %7s  %13s  %13s  %13s  %7s\n' "v (m/s)" outcome COR bonded \
    "eps_p p/s" "T_max p/s (K)" "unstable p/s" "wall (s)"
}

header
declare -A seen
speeds=("$lo" "$hi")
if [ "$scan" -gt 2 ]; then
  speeds=()
  for ((k = 0; k < scan; k++)); do speeds+=($((lo + k * (hi - lo) / (scan - 1)))); done
fi
for ((k = 0; k < ${#speeds[@]}; k += jobs)); do
  for v in "${speeds[@]:k:jobs}"; do run "$v" & done
  wait
done
for v in "${speeds[@]}"; do seen[$v]=$(outcome "$v"); report "$v"; done
if [ "$scan" -gt 2 ]; then
  # the lower edge: the slowest adhesion, and the fastest rebound below it
  first=''
  for v in "${speeds[@]}"; do [ -z "$first" ] && [ "${seen[$v]}" = adhered ] && first=$v; done
  below=''
  for v in "${speeds[@]}"; do [ -n "$first" ] && [ "$v" -lt "$first" ] && [ "${seen[$v]}" = rebounded ] && below=$v; done
  [ -n "$first" ] && [ -n "$below" ] \
    || { echo "vcrit: no bracket in the scan of $scan speeds from $lo to $hi m/s"; exit 1; }
  lo=$below hi=$first
  echo "vcrit: scan of $scan speeds: bracket $lo - $hi m/s" >&2
fi
[ "${seen[$lo]}" = rebounded ] && [ "${seen[$hi]}" = adhered ] \
  || { echo "vcrit: no bracket: $lo m/s ${seen[$lo]}, $hi m/s ${seen[$hi]}"; exit 1; }
while [ $((hi - lo)) -gt "$tol" ]; do
  if [ "$jobs" -gt 1 ]; then
    a=$((lo + (hi - lo) / 3)) b=$((lo + 2 * (hi - lo) / 3))
    run $a & run $b & wait
    report $a; report $b
    if [ "$(outcome $a)" = adhered ]; then hi=$a
    elif [ "$(outcome $b)" = adhered ]; then lo=$a hi=$b
    else lo=$b; fi
  else
    a=$(((lo + hi) / 2))
    run $a; report $a
    if [ "$(outcome $a)" = adhered ]; then hi=$a; else lo=$a; fi
  fi
  for x in $lo $hi; do [ "$(outcome $x)" != error ] || { echo "vcrit: the run at $x m/s failed (log kept in $work/v$x)"; trap - EXIT; exit 1; }; done
  echo "vcrit: bracket $lo - $hi m/s after $(ls -d "$work"/v* | wc -l) runs, $(cat "$work"/v*/wall | awk '{s += $1} END {printf "%.0f", s}') core-seconds" >&2
done
echo "at the bracket's ends:"
header
report $lo
report $hi
cat "$work"/v*/wall | awk -v j="$jobs" '{ s += $1 } END { printf "cost: %d runs, %.0f core-seconds (one rank each, %d side by side)\n", NR, s, j }'
# monotonic: no rebound above an adhesion among all runs
for d in "$work"/v*; do v=${d##*/v}; echo "$v $(outcome "$v")"; done | sort -n | awk '
  $2 == "adhered" && first == "" { first = $1 }
  $2 == "rebounded" && first != "" { late = late " " $1 }
  END { if (late == "") print "outcomes monotonic in the speed over all runs"
        else printf "outcomes NOT monotonic in the speed: rebounded at%s m/s, above the slowest adhesion at %s m/s (the bracket is one edge of several; --scan finds the lowest)\n", late, first }'
echo "simulated V_crit ($case): between $lo and $hi m/s, about $(( (lo + hi) / 2 )) m/s"
