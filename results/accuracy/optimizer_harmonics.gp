# Accuracy against cost: Optimizer: harmonics K (actuator bandwidth) against the limit pi/2 of G_max
# Data: optimizer_harmonics.csv (setting,series,value,error,seconds,note,label; written by quench accuracy). Restyle freely, then rerun: gnuplot optimizer_harmonics.gp
set terminal pngcairo size 1100,720 enhanced font 'Sans,10'
set output 'optimizer_harmonics.png'
set datafile separator ','
set datafile missing ''
set grid
set logscale xy
set format x '10^{%L}'
set format y '10^{%L}'
set title 'Optimizer: harmonics K (actuator bandwidth) against the limit pi/2 of G_max' noenhanced
set xlabel 'wall time per evaluation [s] (best of repeats)' noenhanced
set ylabel 'relative gap (pi/2 - G_max(K)) / (pi/2) of the optimum' noenhanced
set key outside right top noenhanced font ',8'
floor = 1e-17
err(e) = (e > floor ? e : floor)
set label 2 'knob: harmonics K (OptimizerOptions), every other option at its default' at screen 0.01, screen 0.015 font ',8' noenhanced
set bmargin 5
plot 'optimizer_harmonics.csv' using 5:(strcol(2) eq 'nlopt_slsqp (a) peak gmax' ? err($4) : NaN) with linespoints lw 1.5 pt 7 ps 0.9 lc rgb '#1f77b4' title 'nlopt_slsqp (a) peak gmax', \
     'optimizer_harmonics.csv' using 5:(strcol(2) eq 'nlopt_slsqp (a) peak gmax' ? err($4) : NaN):7 with labels offset char 0.8,0.6 left font ',7' textcolor rgb '#1f77b4' noenhanced notitle, \
     'optimizer_harmonics.csv' using 5:(strcol(2) eq 'ipopt (a) peak gmax' ? err($4) : NaN) with linespoints lw 1.5 pt 5 ps 0.9 lc rgb '#d62728' title 'ipopt (a) peak gmax', \
     'optimizer_harmonics.csv' using 5:(strcol(2) eq 'ipopt (a) peak gmax' ? err($4) : NaN):7 with labels offset char 0.8,0.6 left font ',7' textcolor rgb '#d62728' noenhanced notitle, \
     'optimizer_harmonics.csv' using 5:(strcol(2) eq 'nlopt_slsqp (c) rms gmax' ? err($4) : NaN) with linespoints lw 1.5 pt 9 ps 0.9 lc rgb '#2ca02c' title 'nlopt_slsqp (c) rms gmax', \
     'optimizer_harmonics.csv' using 5:(strcol(2) eq 'nlopt_slsqp (c) rms gmax' ? err($4) : NaN):7 with labels offset char 0.8,0.6 left font ',7' textcolor rgb '#2ca02c' noenhanced notitle, \
     'optimizer_harmonics.csv' using 5:(strcol(1) eq '8' ? err($4) : NaN) with points pt 6 ps 2.4 lw 2 lc rgb 'black' title 'quench default (8)'
