# Accuracy against cost: Optimizer: exchange-loop feasibility tolerance against the constraint violation it leaves, (a) at K = 8
# Data: optimizer_exchange_tol_violation.csv (setting,series,value,error,seconds,note,label; written by quench accuracy). Restyle freely, then rerun: gnuplot optimizer_exchange_tol_violation.gp
set terminal pngcairo size 1100,720 enhanced font 'Sans,10'
set output 'optimizer_exchange_tol_violation.png'
set datafile separator ','
set datafile missing ''
set grid
set logscale xy
set format x '10^{%L}'
set format y '10^{%L}'
set title 'Optimizer: exchange-loop feasibility tolerance against the constraint violation it leaves, (a) at K = 8' noenhanced
set xlabel 'wall time per evaluation [s] (best of repeats)' noenhanced
set ylabel 'worst constraint violation before the final projection (dense scan)' noenhanced
set key outside right top noenhanced font ',8'
floor = 1e-17
err(e) = (e > floor ? e : floor)
set label 1 'errors below 1e-17 (exact zeros included) are drawn at 1e-17' at graph 0.01, graph 0.03 font ',8' noenhanced
set label 2 'knob: feasibility_tol (OptimizerOptions): the exchange loop stops when the worst continuum violation is below it' at screen 0.01, screen 0.015 font ',8' noenhanced
set bmargin 5
plot 'optimizer_exchange_tol_violation.csv' using 5:(strcol(2) eq 'nlopt_slsqp' ? err($4) : NaN) with linespoints lw 1.5 pt 7 ps 0.9 lc rgb '#1f77b4' title 'nlopt_slsqp', \
     'optimizer_exchange_tol_violation.csv' using 5:(strcol(2) eq 'nlopt_slsqp' ? err($4) : NaN):7 with labels offset char 0.8,0.6 left font ',7' textcolor rgb '#1f77b4' noenhanced notitle, \
     'optimizer_exchange_tol_violation.csv' using 5:(strcol(2) eq 'ipopt' ? err($4) : NaN) with linespoints lw 1.5 pt 5 ps 0.9 lc rgb '#d62728' title 'ipopt', \
     'optimizer_exchange_tol_violation.csv' using 5:(strcol(2) eq 'ipopt' ? err($4) : NaN):7 with labels offset char 0.8,0.6 left font ',7' textcolor rgb '#d62728' noenhanced notitle, \
     'optimizer_exchange_tol_violation.csv' using 5:(strcol(1) eq '1e-11' ? err($4) : NaN) with points pt 6 ps 2.4 lw 2 lc rgb 'black' title 'quench default (1e-11)'
