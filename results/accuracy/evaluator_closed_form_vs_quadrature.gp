# Accuracy against cost: Averaging evaluator: closed forms (sine, triangle, square) and panels (sq32) against the general quadrature
# Data: evaluator_closed_form_vs_quadrature.csv (setting,series,value,error,seconds,note,label; written by quench accuracy). Restyle freely, then rerun: gnuplot evaluator_closed_form_vs_quadrature.gp
set terminal pngcairo size 1100,720 enhanced font 'Sans,10'
set output 'evaluator_closed_form_vs_quadrature.png'
set datafile separator ','
set datafile missing ''
set grid
set logscale xy
set format x '10^{%L}'
set format y '10^{%L}'
set title 'Averaging evaluator: closed forms (sine, triangle, square) and panels (sq32) against the general quadrature' noenhanced
set xlabel 'wall time per evaluation [s] (best of repeats)' noenhanced
set ylabel 'relative error of mu_bar''(v) and of the boundary v* at a_T = 0.5' noenhanced
set key outside right top noenhanced font ',8'
floor = 1e-17
err(e) = (e > floor ? e : floor)
set label 1 'errors below 1e-17 (exact zeros included) are drawn at 1e-17' at graph 0.01, graph 0.03 font ',8' noenhanced
set label 2 'knob: method: 0 = automatic (closed form, or panels for a series), 1 = general quadrature at its default rel_tol 1e-13' at screen 0.01, screen 0.015 font ',8' noenhanced
set bmargin 5
plot 'evaluator_closed_form_vs_quadrature.csv' using 5:(strcol(2) eq 'sine slope a=0.5 v=1.2' ? err($4) : NaN) with linespoints lw 1.5 pt 7 ps 0.9 lc rgb '#1f77b4' title 'sine slope a=0.5 v=1.2', \
     'evaluator_closed_form_vs_quadrature.csv' using 5:(strcol(2) eq 'sine slope a=0.5 v=1.2' ? err($4) : NaN):7 with labels offset char 0.8,0.6 left font ',7' textcolor rgb '#1f77b4' noenhanced notitle, \
     'evaluator_closed_form_vs_quadrature.csv' using 5:(strcol(2) eq 'triangle slope a=0.5 v=0.3' ? err($4) : NaN) with linespoints lw 1.5 pt 5 ps 0.9 lc rgb '#d62728' title 'triangle slope a=0.5 v=0.3', \
     'evaluator_closed_form_vs_quadrature.csv' using 5:(strcol(2) eq 'triangle slope a=0.5 v=0.3' ? err($4) : NaN):7 with labels offset char 0.8,0.6 left font ',7' textcolor rgb '#d62728' noenhanced notitle, \
     'evaluator_closed_form_vs_quadrature.csv' using 5:(strcol(2) eq 'triangle slope a=0.5 v=1.2' ? err($4) : NaN) with linespoints lw 1.5 pt 9 ps 0.9 lc rgb '#2ca02c' title 'triangle slope a=0.5 v=1.2', \
     'evaluator_closed_form_vs_quadrature.csv' using 5:(strcol(2) eq 'triangle slope a=0.5 v=1.2' ? err($4) : NaN):7 with labels offset char 0.8,0.6 left font ',7' textcolor rgb '#2ca02c' noenhanced notitle, \
     'evaluator_closed_form_vs_quadrature.csv' using 5:(strcol(2) eq 'square slope a=0.5 v=0.3' ? err($4) : NaN) with linespoints lw 1.5 pt 11 ps 0.9 lc rgb '#9467bd' title 'square slope a=0.5 v=0.3', \
     'evaluator_closed_form_vs_quadrature.csv' using 5:(strcol(2) eq 'square slope a=0.5 v=0.3' ? err($4) : NaN):7 with labels offset char 0.8,0.6 left font ',7' textcolor rgb '#9467bd' noenhanced notitle, \
     'evaluator_closed_form_vs_quadrature.csv' using 5:(strcol(2) eq 'square slope a=0.5 v=1.2' ? err($4) : NaN) with linespoints lw 1.5 pt 13 ps 0.9 lc rgb '#ff7f0e' title 'square slope a=0.5 v=1.2', \
     'evaluator_closed_form_vs_quadrature.csv' using 5:(strcol(2) eq 'square slope a=0.5 v=1.2' ? err($4) : NaN):7 with labels offset char 0.8,0.6 left font ',7' textcolor rgb '#ff7f0e' noenhanced notitle, \
     'evaluator_closed_form_vs_quadrature.csv' using 5:(strcol(2) eq 'sine boundary' ? err($4) : NaN) with linespoints lw 1.5 pt 15 ps 0.9 lc rgb '#17becf' title 'sine boundary', \
     'evaluator_closed_form_vs_quadrature.csv' using 5:(strcol(2) eq 'sine boundary' ? err($4) : NaN):7 with labels offset char 0.8,0.6 left font ',7' textcolor rgb '#17becf' noenhanced notitle, \
     'evaluator_closed_form_vs_quadrature.csv' using 5:(strcol(2) eq 'triangle boundary' ? err($4) : NaN) with linespoints lw 1.5 pt 4 ps 0.9 lc rgb '#8c564b' title 'triangle boundary', \
     'evaluator_closed_form_vs_quadrature.csv' using 5:(strcol(2) eq 'triangle boundary' ? err($4) : NaN):7 with labels offset char 0.8,0.6 left font ',7' textcolor rgb '#8c564b' noenhanced notitle, \
     'evaluator_closed_form_vs_quadrature.csv' using 5:(strcol(2) eq 'square boundary' ? err($4) : NaN) with linespoints lw 1.5 pt 6 ps 0.9 lc rgb '#e377c2' title 'square boundary', \
     'evaluator_closed_form_vs_quadrature.csv' using 5:(strcol(2) eq 'square boundary' ? err($4) : NaN):7 with labels offset char 0.8,0.6 left font ',7' textcolor rgb '#e377c2' noenhanced notitle, \
     'evaluator_closed_form_vs_quadrature.csv' using 5:(strcol(2) eq 'sine slope a=2 v=1' ? err($4) : NaN) with linespoints lw 1.5 pt 8 ps 0.9 lc rgb '#7f7f7f' title 'sine slope a=2 v=1', \
     'evaluator_closed_form_vs_quadrature.csv' using 5:(strcol(2) eq 'sine slope a=2 v=1' ? err($4) : NaN):7 with labels offset char 0.8,0.6 left font ',7' textcolor rgb '#7f7f7f' noenhanced notitle, \
     'evaluator_closed_form_vs_quadrature.csv' using 5:(strcol(2) eq 'sq32 slope a=0.5 v=0.3' ? err($4) : NaN) with linespoints lw 1.5 pt 10 ps 0.9 lc rgb '#bcbd22' title 'sq32 slope a=0.5 v=0.3', \
     'evaluator_closed_form_vs_quadrature.csv' using 5:(strcol(2) eq 'sq32 slope a=0.5 v=0.3' ? err($4) : NaN):7 with labels offset char 0.8,0.6 left font ',7' textcolor rgb '#bcbd22' noenhanced notitle, \
     'evaluator_closed_form_vs_quadrature.csv' using 5:(strcol(2) eq 'sq32 slope a=2 v=1' ? err($4) : NaN) with linespoints lw 1.5 pt 12 ps 0.9 lc rgb '#000080' title 'sq32 slope a=2 v=1', \
     'evaluator_closed_form_vs_quadrature.csv' using 5:(strcol(2) eq 'sq32 slope a=2 v=1' ? err($4) : NaN):7 with labels offset char 0.8,0.6 left font ',7' textcolor rgb '#000080' noenhanced notitle, \
     'evaluator_closed_form_vs_quadrature.csv' using 5:(strcol(2) eq 'sq32 boundary' ? err($4) : NaN) with linespoints lw 1.5 pt 14 ps 0.9 lc rgb '#008000' title 'sq32 boundary', \
     'evaluator_closed_form_vs_quadrature.csv' using 5:(strcol(2) eq 'sq32 boundary' ? err($4) : NaN):7 with labels offset char 0.8,0.6 left font ',7' textcolor rgb '#008000' noenhanced notitle, \
     'evaluator_closed_form_vs_quadrature.csv' using 5:(strcol(1) eq '0' ? err($4) : NaN) with points pt 6 ps 2.4 lw 2 lc rgb 'black' title 'quench default (0)'
