# Accuracy against cost: Optimizer: solver tolerance (NLopt x_tol_rel with f_tol_rel in the default ratio; Ipopt tol) at K = 8
# Data: optimizer_solver_tol.csv (setting,series,value,error,seconds,note,label; written by quench accuracy). Restyle freely, then rerun: gnuplot optimizer_solver_tol.gp
set terminal pngcairo size 1100,720 enhanced font 'Sans,10'
set output 'optimizer_solver_tol.png'
set datafile separator ','
set datafile missing ''
set grid
set logscale xy
set format x '10^{%L}'
set format y '10^{%L}'
set title 'Optimizer: solver tolerance (NLopt x_tol_rel with f_tol_rel in the default ratio; Ipopt tol) at K = 8' noenhanced
set xlabel 'wall time per evaluation [s] (best of repeats)' noenhanced
set ylabel 'relative error of the optimum objective' noenhanced
set key outside right top noenhanced font ',8'
floor = 1e-17
err(e) = (e > floor ? e : floor)
set label 1 'errors below 1e-17 (exact zeros included) are drawn at 1e-17' at graph 0.01, graph 0.03 font ',8' noenhanced
set label 2 'knob: x_tol_rel = tau, f_tol_rel = tau x 0.001 (the defaults'' ratio); Ipopt''s tol is 1e3 x max(f_tol_rel, 1e-14) = max(tau, 1e-11)' at screen 0.01, screen 0.015 font ',8' noenhanced
set bmargin 5
plot 'optimizer_solver_tol.csv' using 5:(strcol(2) eq 'nlopt_slsqp (e) rms full_quench' ? err($4) : NaN) with linespoints lw 1.5 pt 7 ps 0.9 lc rgb '#1f77b4' title 'nlopt_slsqp (e) rms full_quench', \
     'optimizer_solver_tol.csv' using 5:(strcol(2) eq 'nlopt_slsqp (e) rms full_quench' ? err($4) : NaN):7 with labels offset char 0.8,0.6 left font ',7' textcolor rgb '#1f77b4' noenhanced notitle, \
     'optimizer_solver_tol.csv' using 5:(strcol(2) eq 'ipopt (e) rms full_quench' ? err($4) : NaN) with linespoints lw 1.5 pt 5 ps 0.9 lc rgb '#d62728' title 'ipopt (e) rms full_quench', \
     'optimizer_solver_tol.csv' using 5:(strcol(2) eq 'ipopt (e) rms full_quench' ? err($4) : NaN):7 with labels offset char 0.8,0.6 left font ',7' textcolor rgb '#d62728' noenhanced notitle, \
     'optimizer_solver_tol.csv' using 5:(strcol(2) eq 'nlopt_slsqp (e) rms stribeck_area' ? err($4) : NaN) with linespoints lw 1.5 pt 9 ps 0.9 lc rgb '#2ca02c' title 'nlopt_slsqp (e) rms stribeck_area', \
     'optimizer_solver_tol.csv' using 5:(strcol(2) eq 'nlopt_slsqp (e) rms stribeck_area' ? err($4) : NaN):7 with labels offset char 0.8,0.6 left font ',7' textcolor rgb '#2ca02c' noenhanced notitle, \
     'optimizer_solver_tol.csv' using 5:(strcol(2) eq 'nlopt_slsqp (a) peak gmax' ? err($4) : NaN) with linespoints lw 1.5 pt 11 ps 0.9 lc rgb '#9467bd' title 'nlopt_slsqp (a) peak gmax', \
     'optimizer_solver_tol.csv' using 5:(strcol(2) eq 'nlopt_slsqp (a) peak gmax' ? err($4) : NaN):7 with labels offset char 0.8,0.6 left font ',7' textcolor rgb '#9467bd' noenhanced notitle, \
     'optimizer_solver_tol.csv' using 5:(strcol(1) eq '1e-12' ? err($4) : NaN) with points pt 6 ps 2.4 lw 2 lc rgb 'black' title 'quench default (1e-12)'
