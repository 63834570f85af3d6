# Accuracy against cost: Smoothed friction tanh(w/eps) vs exact stick-slip: Fig. 11 run (D_T = 8, R_T = 10)
# Data: integrator_smoothed_friction_dithered.csv (setting,series,value,error,seconds,note,label; written by quench accuracy). Restyle freely, then rerun: gnuplot integrator_smoothed_friction_dithered.gp
set terminal pngcairo size 1100,720 enhanced font 'Sans,10'
set output 'integrator_smoothed_friction_dithered.png'
set datafile separator ','
set datafile missing ''
set grid
set logscale xy
set format x '10^{%L}'
set format y '10^{%L}'
set title 'Smoothed friction tanh(w/eps) vs exact stick-slip: Fig. 11 run (D_T = 8, R_T = 10)' noenhanced
set xlabel 'wall time per evaluation [s] (best of repeats)' noenhanced
set ylabel '|A - A_exact| (amplitude), |creep - stick fraction| (stick_fraction)' noenhanced
set key outside right top noenhanced font ',8'
floor = 1e-17
err(e) = (e > floor ? e : floor)
set label 2 'knob: eps (velocity units): sign(w) -> tanh(w/eps)' at screen 0.01, screen 0.015 font ',8' noenhanced
set bmargin 5
plot 'integrator_smoothed_friction_dithered.csv' using 5:(strcol(2) eq 'amplitude' ? err($4) : NaN) with linespoints lw 1.5 pt 7 ps 0.9 lc rgb '#1f77b4' title 'amplitude', \
     'integrator_smoothed_friction_dithered.csv' using 5:(strcol(2) eq 'amplitude' ? err($4) : NaN):7 with labels offset char 0.8,0.6 left font ',7' textcolor rgb '#1f77b4' noenhanced notitle, \
     'integrator_smoothed_friction_dithered.csv' using 5:(strcol(2) eq 'stick_fraction' ? err($4) : NaN) with linespoints lw 1.5 pt 5 ps 0.9 lc rgb '#d62728' title 'stick_fraction', \
     'integrator_smoothed_friction_dithered.csv' using 5:(strcol(2) eq 'stick_fraction' ? err($4) : NaN):7 with labels offset char 0.8,0.6 left font ',7' textcolor rgb '#d62728' noenhanced notitle, \
     'integrator_smoothed_friction_dithered.csv' using 5:(strcol(1) eq '0.001' ? err($4) : NaN) with points pt 6 ps 2.4 lw 2 lc rgb 'black' title 'quench default (0.001)'
