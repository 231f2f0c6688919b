#!/usr/bin/env bash
# The lower edge of the deposition window against the particle's initial temperature: the
# critical velocity bisected by tools/vcrit.sh --axi (examples/coldspray/in.coldspray_axi, the
# substrate at its material's reference temperature) at each temperature, beside eq. 7 (Schmidt
# et al. 2006) evaluated at the same temperature from the same material file. Prints a table,
# writes it with every bisection to DIR, and draws DIR/window.png (gnuplot). The upper edge of
# the window (erosion of the substrate or of the particle) is not modelled by the deck.
# Usage: tools/window.sh [--case cu_cu] [--temperatures "298 500 700"] [--n 16] [--d 25e-6]
#                        [--lo 150] [--hi 800] [--tol 8] [--out DIR] [--lmp PATH] [--plugin PATH]
#                        [--report] [-- extra lmp -var pairs]
#   --report: only print the table and draw the plot from the bisections already in DIR.
# A bisection whose table already holds a result is not run again.
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
case=cu_cu temps="298 500 700" n=16 d=25e-6 lo=150 hi=800 tol=8 out='' report=no
opts=() extra=()
while [ $# -gt 0 ]; do
  case $1 in
    --case) case=$2 ;;
    --temperatures) temps=$2 ;;
    --n) n=$2 ;;
    --d) d=$2 ;;
    --lo) lo=$2 ;;
    --hi) hi=$2 ;;
    --tol) tol=$2 ;;
    --out) out=$2 ;;
    --lmp | --plugin) opts+=("$1" "$2") ;;
    --report) report=yes; shift; continue ;;
    --) shift; extra=("$@"); break ;;
    *) echo "window: unknown option $1" >&2; exit 2 ;;
  esac
  shift 2
done
out=${out:-$here/bench/axisymmetric/out/window/${case}_n${n}}
mkdir -p "$out"
table() { echo "$out/vcrit_T$1.txt"; }
if [ $report = no ]; then
  for T in $temps; do
    f=$(table "$T")
    grep -qs "simulated V_crit" "$f" && continue
    "$here/tools/vcrit.sh" --axi --case "$case" --lo "$lo" --hi "$hi" --tol "$tol" "${opts[@]}" -- \
      -var d "$d" -var n "$n" -var Tp "$T" "${extra[@]}" > "$f" 2>&1 || true
    echo "T_p $T K: $(grep 'simulated V_crit' "$f" || tail -1 "$f")"
  done
fi
dat=$out/window.dat
echo "# T_p (K), V_crit low, high (m/s; 0 0: no bracket), eq. 7 (m/s), core-seconds" > "$dat"
printf '| particle temperature (K) | simulated V_crit (m/s) | eq. 7 (m/s) | cost (core-s) |\n|---|---|---|---|\n'
for T in $temps; do
  f=$(table "$T")
  [ -f "$f" ] || continue
  eq7=$(sed -n 's/^eq\. 7: .*V_crit \([0-9.]*\) m\/s/\1/p' "$f")
  cost=$(sed -n 's/^cost: [0-9]* runs, \([0-9]*\) core-seconds.*/\1/p' "$f")
  if grep -q "simulated V_crit" "$f"; then
    read -r a b < <(sed -n 's/.*between \([0-9]*\) and \([0-9]*\) m\/s.*/\1 \2/p' "$f")
    printf '| %s | %s-%s | %s | %s |\n' "$T" "$a" "$b" "$eq7" "$cost"
  else
    a=0 b=0
    printf '| %s | no bracket (%s) | %s | |\n' "$T" "$(tail -1 "$f")" "$eq7"
  fi
  echo "$T $a $b ${eq7:-0} ${cost:-0}" >> "$dat"
done
if command -v gnuplot > /dev/null; then
  gnuplot <<EOF
set terminal pngcairo size 800,560 font ",11"
set output "$out/window.png"
set xlabel "particle temperature (K)"
set ylabel "critical velocity (m/s)"
set key top right
set offsets 50, 50, 20, 20
set title "$case, d = $d m, n = $n (axisymmetric, tools/vcrit.sh --axi)" noenhanced
plot "$dat" using 1:(\$2 > 0 ? (\$2+\$3)/2 : 1/0):2:3 with yerrorbars pt 7 title "simulated (bracket)", \
     "$dat" using 1:4 with linespoints dt 2 title "eq. 7 (Schmidt et al. 2006)"
EOF
  echo "plot: $out/window.png"
fi
