#!/usr/bin/env bash
# The paper's figures from this example, written to examples/coldspray/figures/:
#   fig3_strain_time.png  particle y-strain against time (Cu on steel 350 m/s, Ti on Ti 100 and
#                         600 m/s); the paper's Fig. 3 is the copper case
#   fig4_vy_35us_<case>.png  vertical velocity at 35 us (Fig. 4), blue -v/4 .. red +v/4
#   fig5_deposit_cu_steel.png  deposit shape of Cu on steel at 350 m/s, without and with
#                         friction 0.3, with the measured h/D0 and flattening (Fig. 5)
#   fig6_ti100_<t>us.png, fig7_ti600_<t>us.png  snapshots coloured by equivalent plastic strain
#                         (0 blue .. 1.5 red) every 10 us (Figs. 6 and 7)
# Usage: bash make_figures.sh [build dir, default ../../build] (lmp from its CMakeCache).
# The figures are of the total-Lagrangian path (-var update 0 -var adapt 0), as in the paper.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
build=$(cd "${1:-$here/../../build}" && pwd)
lmp=$(sed -n 's/^LAMMPS_EXECUTABLE:FILEPATH=//p' "$build/CMakeCache.txt")
out="$here/figures"
work="$out/runs"
mkdir -p "$work"
command -v gnuplot >/dev/null || { echo "make_figures: gnuplot is missing (apt-get install gnuplot-nox)"; exit 1; }

# run <name> <case> <v> [friction]: one impact in its own folder, with pictures and dumps
run() {
  local name=$1 case=$2 v=$3 friction=${4:-0.0}
  mkdir -p "$work/$name"
  (cd "$work/$name" && "$lmp" -in "$here/in.coldspray" -var src "$here" \
     -var plugin "$build/mpsplugin.so" -var case "$case" -var v "$v" -var friction "$friction" \
     -var update 0 -var adapt 0 -var pictures yes -var dumps yes -log log.lammps -screen none)
  grep "^MPS" "$work/$name/log.lammps" | grep -v "^MPS CHECK" | sed "s/^/$name: /"
}
run cu350 cu_steel 350
run cu350_f03 cu_steel 350 0.3
run ti100 ti_ti 100
run ti600 ti_ti 600

# dump frame time in us from the frame's step and the run's time step
dt() { sed -n "s/^timestep *\([0-9][-0-9.e+]*\)$/\1/p" "$work/$1/log.lammps" | head -1; }
snapshots() { # snapshots <run> <prefix>: eps_p pictures renamed by time
  local step t
  for f in "$work/$1"/*.eps.*.png; do
    step=$(basename "$f" | sed 's/.*\.eps\.0*\([0-9][0-9]*\)\.png/\1/; s/^$/0/')
    t=$(awk -v s="$step" -v d="$(dt "$1")" 'BEGIN { printf "%d", s * d * 1e6 + 0.5 }')
    cp "$f" "$out/$2_${t}us.png"
  done
}
snapshots ti100 fig6_ti100
snapshots ti600 fig7_ti600
for r in cu350 ti600; do
  cp "$(ls "$work/$r"/*.vy.*.png | sort | sed -n 2p)" "$out/fig4_vy_35us_$r.png"
done

# last frame of a dump as "type x y" rows
last_frame() {
  awk '/^ITEM: TIMESTEP/ { n = 0; delete rows } /^ITEM: ATOMS/ { atoms = 1; next }
       /^ITEM:/ { atoms = 0 } atoms { rows[++n] = $2 " " $3 " " $4 }
       END { for (i = 1; i <= n; i++) print rows[i] }' "$1"
}
last_frame "$work/cu350/dump.coldspray" >"$work/cu350.final"
last_frame "$work/cu350_f03/dump.coldspray" >"$work/cu350_f03.final"
label() { sed -n 's/.*(h\/D0 \([0-9.]*\)).*(flattening ratio \([0-9.]*\)).*jet length \([0-9.]*\) mm.*/h\/D0 \1, W\/D0 \2, jet \3 mm/p' "$work/$1/log.lammps"; }

gnuplot <<GP
set terminal pngcairo size 640,420 font ",10"
set output "$out/fig3_strain_time.png"
set xlabel "time (us)"; set ylabel "particle y-strain (h/D0 - 1)"
set key bottom left; set grid
plot "$work/cu350/strain_time.dat" u (\$1*1e6):2 w l lw 2 t "Cu on steel, 350 m/s", \
     "$work/ti100/strain_time.dat" u (\$1*1e6):2 w l lw 2 t "Ti on Ti, 100 m/s", \
     "$work/ti600/strain_time.dat" u (\$1*1e6):2 w l lw 2 t "Ti on Ti, 600 m/s"
set terminal pngcairo size 640,560 font ",10"
set output "$out/fig5_deposit_cu_steel.png"
set size ratio -1; unset grid
set xlabel "x (mm)"; set ylabel "y (mm)"
set xrange [6:58]; set yrange [14:56]; set key top left Left reverse samplen 1 font ",9"
plot "$work/cu350.final" u (\$1==1 ? \$2*1e3 : 1/0):(\$3*1e3) w p pt 7 ps 0.35 lc rgb "#c06000" \
       t "Cu, friction 0: $(label cu350)", \
     "$work/cu350_f03.final" u (\$1==1 ? \$2*1e3 : 1/0):(\$3*1e3+13) w p pt 7 ps 0.35 lc rgb "#a00000" \
       t "Cu, friction 0.3 (drawn 13 mm higher): $(label cu350_f03)", \
     "$work/cu350.final" u (\$1!=1 ? \$2*1e3 : 1/0):(\$3*1e3) w p pt 7 ps 0.2 lc rgb "#808080" t "steel"
GP
ls "$out"/*.png | sed "s|^$here/||"
