# Tip deflection of the oscillating plate (examples/elastic/in.plate), H/l0 = 10 and 20.
# gnuplot -e "tip10='DIR10/tip.dat'; tip20='DIR20/tip.dat'" plate_tip.gp   (writes plate_tip.png)
if (!exists("tip10")) tip10 = 'tip10.dat'
if (!exists("tip20")) tip20 = 'tip20.dat'
set terminal pngcairo size 720,400 font "Sans,10"
set output 'plate_tip.png'
set title "Oscillating plate, tensor formulation, plane strain: tip deflection"
set xlabel "time t (s)"
set ylabel "tip deflection y (m)"
set xrange [0:0.7623]
set grid
set key top right box opaque
set yrange [-0.15:0.17]
T_thin = 0.2541
T_fe = 0.2552
set arrow from T_fe, graph 0 to T_fe, graph 1 nohead dt 3 lc rgb "gray40"
set arrow from 2*T_fe, graph 0 to 2*T_fe, graph 1 nohead dt 3 lc rgb "gray40"
set label "T_{FE} = 0.2552 s" at T_fe, graph 0.06 offset 0.5,0 tc rgb "gray30"
set label "2 T_{FE}" at 2*T_fe, graph 0.06 offset 0.5,0 tc rgb "gray30"
plot tip10 using 1:2 with lines lw 1.5 lc rgb "#1f77b4" title "H/l0 = 10 (T = 0.2614 s)", \
     tip20 using 1:2 with lines lw 1.5 dt 2 lc rgb "#d62728" title "H/l0 = 20 (T = 0.2571 s)"
