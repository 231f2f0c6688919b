#!/usr/bin/env bash
# Critical velocity of a material pair by simulation: bisection on the outcome (rebounded or
# adhered) of the 2D cold-spray deck, two impact speeds per round on the machine's cores, and
# the paper's eq. 7 (Schmidt et al. 2006) from the material file beside it:
#   V_crit = sqrt(F1 4 sigma_TS (1 - (T_i - T_R)/(T_m - T_R)) / rho + F2 c_p (T_m - T_i)),
#   F1 = 1.2, F2 = 0.3, T_i = T_R = the material's reference temperature (the deck's state).
# Usage: tools/vcrit.sh [--case ti_ti|cu_cu|cu_steel] [--lo 100] [--hi 1000] [--tol 25]
#                       [--lmp PATH] [--plugin PATH] [-- extra lmp -var pairs]
# The runs are total Lagrangian with the deck's fixed step (-var update 0 -var adapt 0), the path
# the bonding strains of doc/coldspray.md were calibrated on; "-- -var update 0.3 -var adapt 0.5"
# runs the updated reference (the deck's default since 18 Dec 2026).
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
case=ti_ti lo=100 hi=1000 tol=25
lmp=${LMP:-$(sed -n 's/^LAMMPS_EXECUTABLE:FILEPATH=//p' "$here/build/CMakeCache.txt" 2>/dev/null)}
plugin=$here/build/mpsplugin.so
extra=()
while [ $# -gt 0 ]; do
  case $1 in
    --case) case=$2; shift ;;
    --lo) lo=$2; shift ;;
    --hi) hi=$2; shift ;;
    --tol) tol=$2; shift ;;
    --lmp) lmp=$2; shift ;;
    --plugin) plugin=$2; shift ;;
    --) shift; extra=("$@"); break ;;
    *) echo "vcrit: unknown option $1" >&2; exit 2 ;;
  esac
  shift
done
[ -x "$lmp" ] || { echo "vcrit: no lmp (build first, or --lmp PATH)" >&2; exit 2; }
case $case in
  ti_ti) pfile=titanium.mps pmat=Ti_grade2 ;;
  cu_cu | cu_steel) pfile=copper.mps pmat=Cu_OFHC ;;
  *) echo "vcrit: unknown case $case" >&2; exit 2 ;;
esac
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMP_NUM_THREADS=1
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

# eq. 7 from the particle's material block
awk -v mat="$pmat" '
  $1 == "material" { inside = ($2 == mat) }
  inside && $1 == "density" { rho = $2 } inside && $1 == "specific_heat" { cp = $2 }
  inside && $1 == "melting_temperature" { Tm = $2 } inside && $1 == "tensile_strength" { ts = $2 }
  inside && $1 == "reference_temperature" { Tr = $2 }
  END {
    Ti = Tr; mech = 1.2 * 4 * ts * (1 - (Ti - Tr) / (Tm - Tr)) / rho; therm = 0.3 * cp * (Tm - Ti)
    printf "eq. 7 (%s): sigma_TS %.4g Pa, rho %.4g kg/m3, c_p %.4g J/(kg K), T_m %.4g K, T_i = T_R %.4g K\n", mat, ts, rho, cp, Tm, Tr
    printf "eq. 7: mechanical term %.1f m/s, thermal term %.1f m/s, V_crit %.1f m/s\n", sqrt(mech), sqrt(therm), sqrt(mech + therm)
  }' "$here/potentials/$pfile"

outcome() { # speed -> rebounded|adhered
  local v=$1 d="$work/v$1"
  mkdir -p "$d"
  (cd "$d" && "$lmp" -in "$here/examples/coldspray/in.coldspray" -var src "$here/examples/coldspray" \
     -var plugin "$plugin" -var case "$case" -var v "$v" "${extra[@]}" -var update 0 -var adapt 0 -log log.lammps \
     -screen none </dev/null) || { echo "error"; return; }
  sed -n 's/^MPS coldspray [^:]*: \(rebounded\|adhered\) (.*/\1/p' "$d/log.lammps"
}

printf '%8s  %s\n' "v (m/s)" outcome
declare -A seen
for v in $lo $hi; do seen[$v]=$(outcome $v); printf '%8s  %s\n' $v "${seen[$v]}"; done
[ "${seen[$lo]}" = rebounded ] && [ "${seen[$hi]}" = adhered ] \
  || { echo "vcrit: no bracket: $lo m/s ${seen[$lo]}, $hi m/s ${seen[$hi]}"; exit 1; }
while [ $((hi - lo)) -gt "$tol" ]; do
  a=$((lo + (hi - lo) / 3)) b=$((lo + 2 * (hi - lo) / 3))
  outcome $a > "$work/oa" & outcome $b > "$work/ob" & wait
  oa=$(cat "$work/oa") ob=$(cat "$work/ob")
  printf '%8s  %s\n%8s  %s\n' $a "$oa" $b "$ob"
  if [ "$oa" = adhered ]; then hi=$a
  elif [ "$ob" = adhered ]; then lo=$a hi=$b
  else lo=$b; fi
done
echo "simulated V_crit ($case): between $lo and $hi m/s, about $(( (lo + hi) / 2 )) m/s"
