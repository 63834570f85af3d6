# Poincare section R_T t = 2 pi n: x_n vs x'_n, one panel per run (a point: steady; a closed orbit: oscillation).
# Scene: fig10_stribeck_dither - Fig. 10: Stribeck, v0 = 0.05, D_T = 0.4, R_T = 10
# Data: poincare.csv (run,v0,waveform,D_T,t,x,v) (written by quench). Restyle freely, then rerun: gnuplot poincare.gp
set terminal pngcairo size 1200,600 enhanced font 'Sans,10'
set output 'poincare.png'
set datafile separator ','
set datafile missing ''
set grid
set xlabel 'x_n'
set ylabel 'x''_n'
unset key
set multiplot layout 2,2 title 'Fig. 10: Stribeck, v0 = 0.05, D_T = 0.4, R_T = 10' noenhanced
set title 'undithered, v0 = 0.05' noenhanced
plot 'poincare.csv' using 6:($1 == 0 ? $7 : NaN) with points pt 7 ps 0.3 lc 2
set title 'triangle, D_T = 0.4, v0 = 0.05' noenhanced
plot 'poincare.csv' using 6:($1 == 1 ? $7 : NaN) with points pt 7 ps 0.3 lc 2
set title 'sine, D_T = 0.4, v0 = 0.05' noenhanced
plot 'poincare.csv' using 6:($1 == 2 ? $7 : NaN) with points pt 7 ps 0.3 lc 2
set title 'square, D_T = 0.4, v0 = 0.05' noenhanced
plot 'poincare.csv' using 6:($1 == 3 ? $7 : NaN) with points pt 7 ps 0.3 lc 2
unset multiplot
