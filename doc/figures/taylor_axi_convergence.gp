# Foot radius of the bilinear Taylor bar against resolution: axisymmetric, 3D (largest and mean
# over azimuth) and CalculiX CAX8. gnuplot taylor_axi_convergence.gp (reads the .dat, writes
# taylor_axi_convergence.png)
set terminal pngcairo size 700,480 font "Sans,10"
set output 'taylor_axi_convergence.png'
set title "Bilinear Taylor bar, 227 m/s: foot radius against resolution" noenhanced
set xlabel "particles, rings or elements per radius"
set ylabel "Rf (mm)"
set logscale x
set xrange [3.5:36]
set yrange [6.0:7.5]
set xtics (4, 6, 8, 12, 16, 24, 32)
set grid
set key bottom right box opaque noenhanced
set datafile missing "NaN"
plot 'taylor_axi_convergence.dat' using 1:2 with linespoints pt 7 ps 1.2 lw 1.5 lc rgb "#1f77b4" title "MPS axisymmetric", \
     '' using 1:4 with linespoints pt 5 ps 1.1 lw 1.2 lc rgb "#d62728" title "MPS 3D, largest over azimuth", \
     '' using 1:5 with linespoints pt 4 ps 1.1 lw 1.2 dt 2 lc rgb "#d62728" title "MPS 3D, mean over azimuth", \
     '' using 1:7 with linespoints pt 9 ps 1.3 lw 1.2 lc rgb "#2ca02c" title "CalculiX CAX8", \
     7.22 with lines dt 3 lc rgb "gray30" title "published converged FE, 7.22 mm"
