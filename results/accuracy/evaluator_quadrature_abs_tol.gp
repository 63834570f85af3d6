# Accuracy against cost: Averaging evaluator: absolute tolerance of the general quadrature kernel (GSL QAG; decreasing law)
# Data: evaluator_quadrature_abs_tol.csv (setting,series,value,error,seconds,note,label; written by quench accuracy). Restyle freely, then rerun: gnuplot evaluator_quadrature_abs_tol.gp
set terminal pngcairo size 1100,720 enhanced font 'Sans,10'
set output 'evaluator_quadrature_abs_tol.png'
set datafile separator ','
set datafile missing ''
set grid
set logscale xy
set format x '10^{%L}'
set format y '10^{%L}'
set title 'Averaging evaluator: absolute tolerance of the general quadrature kernel (GSL QAG; decreasing law)' noenhanced
set xlabel 'wall time per evaluation [s] (best of repeats)' noenhanced
set ylabel 'relative error of mu_bar''(v)' noenhanced
set key outside right top noenhanced font ',8'
floor = 1e-17
err(e) = (e > floor ? e : floor)
set label 2 'knob: quadrature.abs_tol (AveragingOptions, method = quadrature), rel_tol at its default 1e-13' at screen 0.01, screen 0.015 font ',8' noenhanced
set bmargin 5
plot 'evaluator_quadrature_abs_tol.csv' using 5:(strcol(2) eq 'sq32 slope a=0.5 v=0.3' ? err($4) : NaN) with linespoints lw 1.5 pt 7 ps 0.9 lc rgb '#1f77b4' title 'sq32 slope a=0.5 v=0.3', \
     'evaluator_quadrature_abs_tol.csv' using 5:(strcol(2) eq 'sq32 slope a=0.5 v=0.3' ? err($4) : NaN):7 with labels offset char 0.8,0.6 left font ',7' textcolor rgb '#1f77b4' noenhanced notitle, \
     'evaluator_quadrature_abs_tol.csv' using 5:(strcol(2) eq 'sq32 slope a=2 v=1' ? err($4) : NaN) with linespoints lw 1.5 pt 5 ps 0.9 lc rgb '#d62728' title 'sq32 slope a=2 v=1', \
     'evaluator_quadrature_abs_tol.csv' using 5:(strcol(2) eq 'sq32 slope a=2 v=1' ? err($4) : NaN):7 with labels offset char 0.8,0.6 left font ',7' textcolor rgb '#d62728' noenhanced notitle, \
     'evaluator_quadrature_abs_tol.csv' using 5:(strcol(2) eq 'triangle slope a=0.5 v=0.3' ? err($4) : NaN) with linespoints lw 1.5 pt 9 ps 0.9 lc rgb '#2ca02c' title 'triangle slope a=0.5 v=0.3', \
     'evaluator_quadrature_abs_tol.csv' using 5:(strcol(2) eq 'triangle slope a=0.5 v=0.3' ? err($4) : NaN):7 with labels offset char 0.8,0.6 left font ',7' textcolor rgb '#2ca02c' noenhanced notitle, \
     'evaluator_quadrature_abs_tol.csv' using 5:(strcol(1) eq '1e-15' ? err($4) : NaN) with points pt 6 ps 2.4 lw 2 lc rgb 'black' title 'quench default (1e-15)'
