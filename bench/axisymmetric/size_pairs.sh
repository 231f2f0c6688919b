#!/usr/bin/env bash
# What eq. 7 cannot give, in axisymmetry (tools/vcrit.sh --axi, the deck's defaults: held
# substrate, conduction, updated reference, the instability criterion unless -- says otherwise):
#   size:  the Cu/Cu critical velocity at d = 5, 10, 25 and 50 um, and the exponent b of the
#          power law V_crit ~ d^b fitted to the bracket centres (least squares in log-log);
#   pairs: copper on aluminium and aluminium on copper (-var substrate), beside the like pairs.
# One table per run in bench/axisymmetric/out/size_pairs/n<N>/ (a table that holds its result
# is not run again); the summary goes to stdout.
#   bench/axisymmetric/size_pairs.sh [--n 16] [--hi 800] [--lmp PATH] [--plugin PATH]
#       [--only size|pairs] [--report] [-- extra lmp -var pairs]
# --hi: the upper end of every bracket (at n >= 24 a run far above V_crit can crush a jet particle
# until fix mps/dt's floor stops it: 650 is above every copper and aluminium bracket there).
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
n=16 hi=800 only='' report=no opts=() extra=()
while [ $# -gt 0 ]; do
  case $1 in
    --n) n=$2; shift 2 ;;
    --hi) hi=$2; shift 2 ;;
    --only) only=$2; shift 2 ;;
    --lmp | --plugin) opts+=("$1" "$2"); shift 2 ;;
    --report) report=yes; shift ;;
    --) shift; extra=("$@"); break ;;
    *) echo "size_pairs.sh: unknown option $1" >&2; exit 2 ;;
  esac
done
out=$here/out/size_pairs/n$n
mkdir -p "$out"
bisect() { # table case substrate d lo hi (hi: at most --hi)
  local f=$out/$1.txt top=$6
  [ "$top" -gt "$hi" ] && top=$hi
  [ $report = yes ] && return 0
  grep -qs "simulated V_crit" "$f" && return 0
  "$root/tools/vcrit.sh" --axi --case "$2" --lo "$5" --hi "$top" --tol 8 "${opts[@]}" -- \
    -var d "$4" -var n "$n" -var substrate "$3" "${extra[@]}" > "$f" 2>&1 || true
}
bracket() { # table -> "lo hi" or "- -"
  local f=$out/$1.txt
  if grep -qs "simulated V_crit" "$f"; then
    sed -n 's/.*between \([0-9]*\) and \([0-9]*\) m\/s.*/\1 \2/p' "$f"
  else
    echo "- -"
  fi
}
cost() { sed -n 's/^cost: [0-9]* runs, \([0-9]*\) core-seconds.*/\1/p' "$out/$1.txt" 2>/dev/null; }

if [ "$only" != pairs ]; then
  for d in 5 10 25 50; do bisect "size_cu_d$d" cu_cu cu_cu "${d}e-6" 150 800; done
  echo "Cu/Cu against size, n = $n:"
  printf '| d (um) | V_crit (m/s) | cost (core-s) |\n|---|---|---|\n'
  fit=$(mktemp)
  for d in 5 10 25 50; do
    read -r a b < <(bracket "size_cu_d$d")
    printf '| %s | %s-%s | %s |\n' "$d" "$a" "$b" "$(cost "size_cu_d$d")"
    [ "$a" != - ] && echo "$d $a $b" >> "$fit"
  done
  awk '{ x = log($1); y = log(($2 + $3) / 2); sx += x; sy += y; sxx += x * x; sxy += x * y; k++ }
       END { if (k > 1) printf "power law V_crit ~ d^b over %d sizes: b = %.3f\n", k, (k * sxy - sx * sy) / (k * sxx - sx * sx) }' "$fit"
  rm -f "$fit"
fi
if [ "$only" != size ]; then
  bisect pair_cu_on_cu cu_cu cu_cu 25e-6 150 800
  bisect pair_al_on_al al_al al_al 25e-6 100 800
  bisect pair_cu_on_al cu_cu al_al 25e-6 100 900
  bisect pair_al_on_cu al_al cu_cu 25e-6 100 700
  echo "pairs, d = 25 um, n = $n:"
  printf '| particle on substrate | V_crit (m/s) | cost (core-s) |\n|---|---|---|\n'
  for p in cu_on_cu al_on_al cu_on_al al_on_cu; do
    read -r a b < <(bracket "pair_$p")
    printf '| %s | %s-%s | %s |\n' "${p//_/ }" "$a" "$b" "$(cost "pair_$p")"
  done
fi
