# Accuracy against cost: Stability: relative tolerance of the unstable-area quadrature over a_T (decreasing law)
# Data: evaluator_area_tolerance.csv (setting,series,value,error,seconds,note,label; written by quench accuracy). Restyle freely, then rerun: gnuplot evaluator_area_tolerance.gp
set terminal pngcairo size 1100,720 enhanced font 'Sans,10'
set output 'evaluator_area_tolerance.png'
set datafile separator ','
set datafile missing ''
set grid
set logscale xy
set format x '10^{%L}'
set format y '10^{%L}'
set title 'Stability: relative tolerance of the unstable-area quadrature over a_T (decreasing law)' noenhanced
set xlabel 'wall time per evaluation [s] (best of repeats)' noenhanced
set ylabel 'relative error of the unstable area in a_T 0..1.5, v0 0..1' noenhanced
set key outside right top noenhanced font ',8'
floor = 1e-17
err(e) = (e > floor ? e : floor)
set label 2 'knob: area_rel_tol (StabilityOptions); evaluator at its defaults' at screen 0.01, screen 0.015 font ',8' noenhanced
set bmargin 5
plot 'evaluator_area_tolerance.csv' using 5:(strcol(2) eq 'sq32 area' ? err($4) : NaN) with linespoints lw 1.5 pt 7 ps 0.9 lc rgb '#1f77b4' title 'sq32 area', \
     'evaluator_area_tolerance.csv' using 5:(strcol(2) eq 'sq32 area' ? err($4) : NaN):7 with labels offset char 0.8,0.6 left font ',7' textcolor rgb '#1f77b4' noenhanced notitle, \
     'evaluator_area_tolerance.csv' using 5:(strcol(2) eq 'triangle area' ? err($4) : NaN) with linespoints lw 1.5 pt 5 ps 0.9 lc rgb '#d62728' title 'triangle area', \
     'evaluator_area_tolerance.csv' using 5:(strcol(2) eq 'triangle area' ? err($4) : NaN):7 with labels offset char 0.8,0.6 left font ',7' textcolor rgb '#d62728' noenhanced notitle, \
     'evaluator_area_tolerance.csv' using 5:(strcol(2) eq 'sine area' ? err($4) : NaN) with linespoints lw 1.5 pt 9 ps 0.9 lc rgb '#2ca02c' title 'sine area', \
     'evaluator_area_tolerance.csv' using 5:(strcol(2) eq 'sine area' ? err($4) : NaN):7 with labels offset char 0.8,0.6 left font ',7' textcolor rgb '#2ca02c' noenhanced notitle, \
     'evaluator_area_tolerance.csv' using 5:(strcol(2) eq 'square area' ? err($4) : NaN) with linespoints lw 1.5 pt 11 ps 0.9 lc rgb '#9467bd' title 'square area', \
     'evaluator_area_tolerance.csv' using 5:(strcol(2) eq 'square area' ? err($4) : NaN):7 with labels offset char 0.8,0.6 left font ',7' textcolor rgb '#9467bd' noenhanced notitle, \
     'evaluator_area_tolerance.csv' using 5:(strcol(1) eq '1e-07' ? err($4) : NaN) with points pt 6 ps 2.4 lw 2 lc rgb 'black' title 'quench default (1e-07)'
