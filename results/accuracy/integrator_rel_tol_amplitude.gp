# Accuracy against cost: Integrator step tolerance: limit-cycle amplitude (Fig. 11 run, D_T = 8)
# Data: integrator_rel_tol_amplitude.csv (setting,series,value,error,seconds,note,label; written by quench accuracy). Restyle freely, then rerun: gnuplot integrator_rel_tol_amplitude.gp
set terminal pngcairo size 1100,720 enhanced font 'Sans,10'
set output 'integrator_rel_tol_amplitude.png'
set datafile separator ','
set datafile missing ''
set grid
set logscale xy
set format x '10^{%L}'
set format y '10^{%L}'
set title 'Integrator step tolerance: limit-cycle amplitude (Fig. 11 run, D_T = 8)' noenhanced
set xlabel 'wall time per evaluation [s] (best of repeats)' noenhanced
set ylabel '|A - A_ref|, A = max x - min x late in the run' noenhanced
set key outside right top noenhanced font ',8'
floor = 1e-17
err(e) = (e > floor ? e : floor)
set label 2 'knob: rel_tol (abs_tol = rel_tol x 0.01)' at screen 0.01, screen 0.015 font ',8' noenhanced
set bmargin 5
plot 'integrator_rel_tol_amplitude.csv' using 5:(strcol(2) eq 'dopri5' ? err($4) : NaN) with linespoints lw 1.5 pt 7 ps 0.9 lc rgb '#1f77b4' title 'dopri5', \
     'integrator_rel_tol_amplitude.csv' using 5:(strcol(2) eq 'dopri5' ? err($4) : NaN):7 with labels offset char 0.8,0.6 left font ',7' textcolor rgb '#1f77b4' noenhanced notitle, \
     'integrator_rel_tol_amplitude.csv' using 5:(strcol(2) eq 'dop853' ? err($4) : NaN) with linespoints lw 1.5 pt 5 ps 0.9 lc rgb '#d62728' title 'dop853', \
     'integrator_rel_tol_amplitude.csv' using 5:(strcol(2) eq 'dop853' ? err($4) : NaN):7 with labels offset char 0.8,0.6 left font ',7' textcolor rgb '#d62728' noenhanced notitle, \
     'integrator_rel_tol_amplitude.csv' using 5:(strcol(2) eq 'taylor' ? err($4) : NaN) with linespoints lw 1.5 pt 9 ps 0.9 lc rgb '#2ca02c' title 'taylor', \
     'integrator_rel_tol_amplitude.csv' using 5:(strcol(2) eq 'taylor' ? err($4) : NaN):7 with labels offset char 0.8,0.6 left font ',7' textcolor rgb '#2ca02c' noenhanced notitle, \
     'integrator_rel_tol_amplitude.csv' using 5:(strcol(1) eq '1e-10' ? err($4) : NaN) with points pt 6 ps 2.4 lw 2 lc rgb 'black' title 'quench default (1e-10)'
