# Accuracy against cost: Cost of resolving the dither: slow motion at fixed a_T = 0.8 as R_T grows
# Data: integrator_dither_frequency.csv (setting,series,value,error,seconds,note,label; written by quench accuracy). Restyle freely, then rerun: gnuplot integrator_dither_frequency.gp
set terminal pngcairo size 1100,720 enhanced font 'Sans,10'
set output 'integrator_dither_frequency.png'
set datafile separator ','
set datafile missing ''
set grid
set logscale xy
set format x '10^{%L}'
set format y '10^{%L}'
set title 'Cost of resolving the dither: slow motion at fixed a_T = 0.8 as R_T grows' noenhanced
set xlabel 'wall time per evaluation [s] (best of repeats)' noenhanced
set ylabel 'max_n |x(t_n) - Z(t_n)|: slow motion against the averaged equation (12)' noenhanced
set key outside right top noenhanced font ',8'
floor = 1e-17
err(e) = (e > floor ? e : floor)
set label 2 'knob: R_T (D_T = a_T R_T, a_T = 0.8)' at screen 0.01, screen 0.015 font ',8' noenhanced
set bmargin 5
plot 'integrator_dither_frequency.csv' using 5:(strcol(2) eq 'dopri5' ? err($4) : NaN) with linespoints lw 1.5 pt 7 ps 0.9 lc rgb '#1f77b4' title 'dopri5', \
     'integrator_dither_frequency.csv' using 5:(strcol(2) eq 'dopri5' ? err($4) : NaN):7 with labels offset char 0.8,0.6 left font ',7' textcolor rgb '#1f77b4' noenhanced notitle, \
     'integrator_dither_frequency.csv' using 5:(strcol(2) eq 'dop853' ? err($4) : NaN) with linespoints lw 1.5 pt 5 ps 0.9 lc rgb '#d62728' title 'dop853', \
     'integrator_dither_frequency.csv' using 5:(strcol(2) eq 'dop853' ? err($4) : NaN):7 with labels offset char 0.8,0.6 left font ',7' textcolor rgb '#d62728' noenhanced notitle, \
     'integrator_dither_frequency.csv' using 5:(strcol(2) eq 'dopri5_rel_tol_1e-12' ? err($4) : NaN) with linespoints lw 1.5 pt 9 ps 0.9 lc rgb '#2ca02c' title 'dopri5_rel_tol_1e-12', \
     'integrator_dither_frequency.csv' using 5:(strcol(2) eq 'dopri5_rel_tol_1e-12' ? err($4) : NaN):7 with labels offset char 0.8,0.6 left font ',7' textcolor rgb '#2ca02c' noenhanced notitle, \
     'integrator_dither_frequency.csv' using 5:(strcol(1) eq '10' ? err($4) : NaN) with points pt 6 ps 2.4 lw 2 lc rgb 'black' title 'quench default (R_T = 10)'
