# Period error of the oscillating plate against resolution, log-log.
# gnuplot plate_convergence.gp   (reads plate_convergence.dat, writes plate_convergence.png)
set terminal pngcairo size 600,440 font "Sans,10"
set output 'plate_convergence.png'
set title "Oscillating plate: period error vs resolution (tensor, re 1.5 l0)"
set xlabel "particles across the thickness H/l0"
set ylabel "period error (%)"
set logscale xy
set xrange [4:25]
set yrange [0.02:20]
set xtics (5, 10, 20)
set grid
set key bottom left box opaque noenhanced spacing 1.1 font ",9"
# reference slope through the FE-relative error at H/l0 = 10
s16(x) = 2.414 * (10.0/x)**1.6
plot 'plate_convergence.dat' using 1:3 with linespoints pt 7 ps 1.2 lw 1.5 lc rgb "#1f77b4" title "vs thin plate 0.2541 s", \
     '' using 1:4 with linespoints pt 5 ps 1.2 lw 1.5 lc rgb "#d62728" title "vs plane-strain FE 0.2552 s", \
     '' using 1:6 with points pt 6 ps 1.2 lc rgb "#1f77b4" title "in.plate_convergence print (2-period FFT), vs thin plate", \
     s16(x) with lines dt 2 lc rgb "gray40" title "slope -1.6", \
     '-' using 1:2 with points pt 9 ps 1.5 lc rgb "#2ca02c" title "SPHinXsys at H/dx 10: T about 0.278 s", \
     '-' using 1:2:3 with yerrorbars pt 11 ps 1.5 lc rgb "#9467bd" title "PySPH at H/dx 10: T 0.283-0.285 s"
# other particle codes at H/dx = 10 (physics.md), errors against the thin plate 0.2541 s
10 9.41
e
10 11.77 0.39
e
