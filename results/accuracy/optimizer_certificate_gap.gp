# Accuracy against cost: Optimizer: certified gap of the unit-peak G_max optimum against the exchange tolerance
# Data: optimizer_certificate_gap.csv (setting,series,value,error,seconds,note,label; written by quench accuracy). Restyle freely, then rerun: gnuplot optimizer_certificate_gap.gp
set terminal pngcairo size 1100,720 enhanced font 'Sans,10'
set output 'optimizer_certificate_gap.png'
set datafile separator ','
set datafile missing ''
set grid
set logscale xy
set format x '10^{%L}'
set format y '10^{%L}'
set title 'Optimizer: certified gap of the unit-peak G_max optimum against the exchange tolerance' noenhanced
set xlabel 'wall time per evaluation [s] (best of repeats)' noenhanced
set ylabel 'bound - G_max, the dual-LP bound on every K-harmonic unit-peak waveform minus the optimum (>= 0)' noenhanced
set key outside right top noenhanced font ',8'
floor = 1e-17
err(e) = (e > floor ? e : floor)
set label 2 'knob: feasibility_tol (the exchange loop''s target violation on the continuum)' at screen 0.01, screen 0.015 font ',8' noenhanced
set bmargin 5
plot 'optimizer_certificate_gap.csv' using 5:(strcol(2) eq 'K = 8' ? err($4) : NaN) with linespoints lw 1.5 pt 7 ps 0.9 lc rgb '#1f77b4' title 'K = 8', \
     'optimizer_certificate_gap.csv' using 5:(strcol(2) eq 'K = 8' ? err($4) : NaN):7 with labels offset char 0.8,0.6 left font ',7' textcolor rgb '#1f77b4' noenhanced notitle, \
     'optimizer_certificate_gap.csv' using 5:(strcol(2) eq 'K = 32' ? err($4) : NaN) with linespoints lw 1.5 pt 5 ps 0.9 lc rgb '#d62728' title 'K = 32', \
     'optimizer_certificate_gap.csv' using 5:(strcol(2) eq 'K = 32' ? err($4) : NaN):7 with labels offset char 0.8,0.6 left font ',7' textcolor rgb '#d62728' noenhanced notitle, \
     'optimizer_certificate_gap.csv' using 5:(strcol(1) eq '1e-11' ? err($4) : NaN) with points pt 6 ps 2.4 lw 2 lc rgb 'black' title 'quench default (1e-11)'
