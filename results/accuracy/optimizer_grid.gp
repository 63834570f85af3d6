# Accuracy against cost: Optimizer: initial constraint grid (cuts per family on [0, pi/2]), (a) unit-peak G_max at K = 8
# Data: optimizer_grid.csv (setting,series,value,error,seconds,note,label; written by quench accuracy). Restyle freely, then rerun: gnuplot optimizer_grid.gp
set terminal pngcairo size 1100,720 enhanced font 'Sans,10'
set output 'optimizer_grid.png'
set datafile separator ','
set datafile missing ''
set grid
set logscale xy
set format x '10^{%L}'
set format y '10^{%L}'
set title 'Optimizer: initial constraint grid (cuts per family on [0, pi/2]), (a) unit-peak G_max at K = 8' noenhanced
set xlabel 'wall time per evaluation [s] (best of repeats)' noenhanced
set ylabel 'relative error of the optimum G_max (after the exact unit-peak projection)' noenhanced
set key outside right top noenhanced font ',8'
floor = 1e-17
err(e) = (e > floor ? e : floor)
set label 2 'knob: initial_cuts (OptimizerOptions; default 0 = 4K + 16 = 48): grid only (max_exchange_rounds = 1) and grid followed by the default exchange loop' at screen 0.01, screen 0.015 font ',8' noenhanced
set bmargin 5
plot 'optimizer_grid.csv' using 5:(strcol(2) eq 'nlopt_slsqp grid only' ? err($4) : NaN) with linespoints lw 1.5 pt 7 ps 0.9 lc rgb '#1f77b4' title 'nlopt_slsqp grid only', \
     'optimizer_grid.csv' using 5:(strcol(2) eq 'nlopt_slsqp grid only' ? err($4) : NaN):7 with labels offset char 0.8,0.6 left font ',7' textcolor rgb '#1f77b4' noenhanced notitle, \
     'optimizer_grid.csv' using 5:(strcol(2) eq 'ipopt grid only' ? err($4) : NaN) with linespoints lw 1.5 pt 5 ps 0.9 lc rgb '#d62728' title 'ipopt grid only', \
     'optimizer_grid.csv' using 5:(strcol(2) eq 'ipopt grid only' ? err($4) : NaN):7 with labels offset char 0.8,0.6 left font ',7' textcolor rgb '#d62728' noenhanced notitle, \
     'optimizer_grid.csv' using 5:(strcol(2) eq 'nlopt_slsqp grid + exchange' ? err($4) : NaN) with linespoints lw 1.5 pt 9 ps 0.9 lc rgb '#2ca02c' title 'nlopt_slsqp grid + exchange', \
     'optimizer_grid.csv' using 5:(strcol(2) eq 'nlopt_slsqp grid + exchange' ? err($4) : NaN):7 with labels offset char 0.8,0.6 left font ',7' textcolor rgb '#2ca02c' noenhanced notitle, \
     'optimizer_grid.csv' using 5:(strcol(1) eq '48' ? err($4) : NaN) with points pt 6 ps 2.4 lw 2 lc rgb 'black' title 'quench default (48)'
