# Coating growth from an mps_coating --series file: thickness (left axis) and porosity (right
# axis) against the number of bodies deposited.
#   gnuplot -e "in='coating_series.dat'; out='coating.png'" tools/coating_plot.gp
# Series columns: step bodies deposited DE thickness[m] Ra[m] Rq[m] porosity.

if (!exists("in") || !exists("out")) {
  print "usage: gnuplot -e \"in='SERIES'; out='PNG'\" tools/coating_plot.gp"
  exit status 2
}

set encoding utf8
if (strstrt(GPVAL_TERMINALS, "pngcairo") > 0) {
  set terminal pngcairo size 900,600 font ",11"
} else {
  set terminal png size 900,600
}
set output out

set title "coating growth (".in.")" noenhanced
set xlabel "bodies deposited"
set ylabel "thickness (µm)"
set y2label "porosity (%)"
set ytics nomirror
set y2tics
set yrange [0:*]
set y2range [0:*]
set grid
set key top left

plot in using 3:($5 * 1e6) axes x1y1 with linespoints pt 7 title "thickness", \
     in using 3:($8 * 100) axes x1y2 with linespoints pt 5 title "porosity"
