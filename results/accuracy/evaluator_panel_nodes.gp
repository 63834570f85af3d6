# Accuracy against cost: Averaging evaluator: Gauss-Legendre nodes per panel (decreasing law; sq32 = 32-harmonic unit-peak square series)
# Data: evaluator_panel_nodes.csv (setting,series,value,error,seconds,note,label; written by quench accuracy). Restyle freely, then rerun: gnuplot evaluator_panel_nodes.gp
set terminal pngcairo size 1100,720 enhanced font 'Sans,10'
set output 'evaluator_panel_nodes.png'
set datafile separator ','
set datafile missing ''
set grid
set logscale xy
set format x '10^{%L}'
set format y '10^{%L}'
set title 'Averaging evaluator: Gauss-Legendre nodes per panel (decreasing law; sq32 = 32-harmonic unit-peak square series)' noenhanced
set xlabel 'wall time per evaluation [s] (best of repeats)' noenhanced
set ylabel 'relative error of mu_bar''(v) and of the boundary v* at a_T = 0.5' noenhanced
set key outside right top noenhanced font ',8'
floor = 1e-17
err(e) = (e > floor ? e : floor)
set label 1 'errors below 1e-17 (exact zeros included) are drawn at 1e-17' at graph 0.01, graph 0.03 font ',8' noenhanced
set label 2 'knob: panel_nodes (AveragingOptions), panel_resolution at its default 2' at screen 0.01, screen 0.015 font ',8' noenhanced
set bmargin 5
plot 'evaluator_panel_nodes.csv' using 5:(strcol(2) eq 'sq32 slope a=0.5 v=0.3' ? err($4) : NaN) with linespoints lw 1.5 pt 7 ps 0.9 lc rgb '#1f77b4' title 'sq32 slope a=0.5 v=0.3', \
     'evaluator_panel_nodes.csv' using 5:(strcol(2) eq 'sq32 slope a=0.5 v=0.3' ? err($4) : NaN):7 with labels offset char 0.8,0.6 left font ',7' textcolor rgb '#1f77b4' noenhanced notitle, \
     'evaluator_panel_nodes.csv' using 5:(strcol(2) eq 'sq32 slope a=0.5 v=1.2' ? err($4) : NaN) with linespoints lw 1.5 pt 5 ps 0.9 lc rgb '#d62728' title 'sq32 slope a=0.5 v=1.2', \
     'evaluator_panel_nodes.csv' using 5:(strcol(2) eq 'sq32 slope a=0.5 v=1.2' ? err($4) : NaN):7 with labels offset char 0.8,0.6 left font ',7' textcolor rgb '#d62728' noenhanced notitle, \
     'evaluator_panel_nodes.csv' using 5:(strcol(2) eq 'sq32 slope a=2 v=1' ? err($4) : NaN) with linespoints lw 1.5 pt 9 ps 0.9 lc rgb '#2ca02c' title 'sq32 slope a=2 v=1', \
     'evaluator_panel_nodes.csv' using 5:(strcol(2) eq 'sq32 slope a=2 v=1' ? err($4) : NaN):7 with labels offset char 0.8,0.6 left font ',7' textcolor rgb '#2ca02c' noenhanced notitle, \
     'evaluator_panel_nodes.csv' using 5:(strcol(2) eq 'sq32 boundary' ? err($4) : NaN) with linespoints lw 1.5 pt 11 ps 0.9 lc rgb '#9467bd' title 'sq32 boundary', \
     'evaluator_panel_nodes.csv' using 5:(strcol(2) eq 'sq32 boundary' ? err($4) : NaN):7 with labels offset char 0.8,0.6 left font ',7' textcolor rgb '#9467bd' noenhanced notitle, \
     'evaluator_panel_nodes.csv' using 5:(strcol(2) eq 'sine slope a=0.5 v=0.3' ? err($4) : NaN) with linespoints lw 1.5 pt 13 ps 0.9 lc rgb '#ff7f0e' title 'sine slope a=0.5 v=0.3', \
     'evaluator_panel_nodes.csv' using 5:(strcol(2) eq 'sine slope a=0.5 v=0.3' ? err($4) : NaN):7 with labels offset char 0.8,0.6 left font ',7' textcolor rgb '#ff7f0e' noenhanced notitle, \
     'evaluator_panel_nodes.csv' using 5:(strcol(2) eq 'sine slope a=2 v=1' ? err($4) : NaN) with linespoints lw 1.5 pt 15 ps 0.9 lc rgb '#17becf' title 'sine slope a=2 v=1', \
     'evaluator_panel_nodes.csv' using 5:(strcol(2) eq 'sine slope a=2 v=1' ? err($4) : NaN):7 with labels offset char 0.8,0.6 left font ',7' textcolor rgb '#17becf' noenhanced notitle, \
     'evaluator_panel_nodes.csv' using 5:(strcol(1) eq '10' ? err($4) : NaN) with points pt 6 ps 2.4 lw 2 lc rgb 'black' title 'quench default (10)'
