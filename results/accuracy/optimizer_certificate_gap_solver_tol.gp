# Accuracy against cost: Optimizer: certified gap against the solver tolerance x_tol_rel (K = 8)
# Data: optimizer_certificate_gap_solver_tol.csv (setting,series,value,error,seconds,note,label; written by quench accuracy). Restyle freely, then rerun: gnuplot optimizer_certificate_gap_solver_tol.gp
set terminal pngcairo size 1100,720 enhanced font 'Sans,10'
set output 'optimizer_certificate_gap_solver_tol.png'
set datafile separator ','
set datafile missing ''
set grid
set logscale xy
set format x '10^{%L}'
set format y '10^{%L}'
set title 'Optimizer: certified gap against the solver tolerance x_tol_rel (K = 8)' noenhanced
set xlabel 'wall time per evaluation [s] (best of repeats)' noenhanced
set ylabel '|optimum - bound|, in the objective''s units (>= 0)' noenhanced
set key outside right top noenhanced font ',8'
floor = 1e-17
err(e) = (e > floor ? e : floor)
set label 2 'knob: x_tol_rel (NLopt SLSQP''s relative tolerance on b; f_tol_rel at its default 1e-15)' at screen 0.01, screen 0.015 font ',8' noenhanced
set bmargin 5
plot 'optimizer_certificate_gap_solver_tol.csv' using 5:(strcol(2) eq '(a) peak gmax' ? err($4) : NaN) with linespoints lw 1.5 pt 7 ps 0.9 lc rgb '#1f77b4' title '(a) peak gmax', \
     'optimizer_certificate_gap_solver_tol.csv' using 5:(strcol(2) eq '(a) peak gmax' ? err($4) : NaN):7 with labels offset char 0.8,0.6 left font ',7' textcolor rgb '#1f77b4' noenhanced notitle, \
     'optimizer_certificate_gap_solver_tol.csv' using 5:(strcol(2) eq '(e) rms full_quench' ? err($4) : NaN) with linespoints lw 1.5 pt 5 ps 0.9 lc rgb '#d62728' title '(e) rms full_quench', \
     'optimizer_certificate_gap_solver_tol.csv' using 5:(strcol(2) eq '(e) rms full_quench' ? err($4) : NaN):7 with labels offset char 0.8,0.6 left font ',7' textcolor rgb '#d62728' noenhanced notitle, \
     'optimizer_certificate_gap_solver_tol.csv' using 5:(strcol(1) eq '1e-12' ? err($4) : NaN) with points pt 6 ps 2.4 lw 2 lc rgb 'black' title 'quench default (1e-12)'
