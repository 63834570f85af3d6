# Accuracy against cost: Integrator work-precision: final-state error against time, three runs
# Data: integrator_work_precision.csv (setting,series,value,error,seconds,note,label; written by quench accuracy). Restyle freely, then rerun: gnuplot integrator_work_precision.gp
set terminal pngcairo size 1100,720 enhanced font 'Sans,10'
set output 'integrator_work_precision.png'
set datafile separator ','
set datafile missing ''
set grid
set logscale xy
set format x '10^{%L}'
set format y '10^{%L}'
set title 'Integrator work-precision: final-state error against time, three runs' noenhanced
set xlabel 'wall time per evaluation [s] (best of repeats)' noenhanced
set ylabel '|(x, x'') - reference| at t_end' noenhanced
set key outside right top noenhanced font ',8'
floor = 1e-17
err(e) = (e > floor ? e : floor)
set label 2 'knob: rel_tol (abs_tol = rel_tol x 0.01), per method' at screen 0.01, screen 0.015 font ',8' noenhanced
set bmargin 5
plot 'integrator_work_precision.csv' using 5:(strcol(2) eq 'fig11_taylor' ? err($4) : NaN) with linespoints lw 1.5 pt 7 ps 0.9 lc rgb '#1f77b4' title 'fig11_taylor', \
     'integrator_work_precision.csv' using 5:(strcol(2) eq 'fig11_taylor' ? err($4) : NaN):7 with labels offset char 0.8,0.6 left font ',7' textcolor rgb '#1f77b4' noenhanced notitle, \
     'integrator_work_precision.csv' using 5:(strcol(2) eq 'fig11_dop853' ? err($4) : NaN) with linespoints lw 1.5 pt 5 ps 0.9 lc rgb '#d62728' title 'fig11_dop853', \
     'integrator_work_precision.csv' using 5:(strcol(2) eq 'fig11_dop853' ? err($4) : NaN):7 with labels offset char 0.8,0.6 left font ',7' textcolor rgb '#d62728' noenhanced notitle, \
     'integrator_work_precision.csv' using 5:(strcol(2) eq 'fig11_dopri5' ? err($4) : NaN) with linespoints lw 1.5 pt 9 ps 0.9 lc rgb '#2ca02c' title 'fig11_dopri5', \
     'integrator_work_precision.csv' using 5:(strcol(2) eq 'fig11_dopri5' ? err($4) : NaN):7 with labels offset char 0.8,0.6 left font ',7' textcolor rgb '#2ca02c' noenhanced notitle, \
     'integrator_work_precision.csv' using 5:(strcol(2) eq 'stribeck_taylor' ? err($4) : NaN) with linespoints lw 1.5 pt 11 ps 0.9 lc rgb '#9467bd' title 'stribeck_taylor', \
     'integrator_work_precision.csv' using 5:(strcol(2) eq 'stribeck_taylor' ? err($4) : NaN):7 with labels offset char 0.8,0.6 left font ',7' textcolor rgb '#9467bd' noenhanced notitle, \
     'integrator_work_precision.csv' using 5:(strcol(2) eq 'stribeck_dop853' ? err($4) : NaN) with linespoints lw 1.5 pt 13 ps 0.9 lc rgb '#ff7f0e' title 'stribeck_dop853', \
     'integrator_work_precision.csv' using 5:(strcol(2) eq 'stribeck_dop853' ? err($4) : NaN):7 with labels offset char 0.8,0.6 left font ',7' textcolor rgb '#ff7f0e' noenhanced notitle, \
     'integrator_work_precision.csv' using 5:(strcol(2) eq 'stribeck_dopri5' ? err($4) : NaN) with linespoints lw 1.5 pt 15 ps 0.9 lc rgb '#17becf' title 'stribeck_dopri5', \
     'integrator_work_precision.csv' using 5:(strcol(2) eq 'stribeck_dopri5' ? err($4) : NaN):7 with labels offset char 0.8,0.6 left font ',7' textcolor rgb '#17becf' noenhanced notitle, \
     'integrator_work_precision.csv' using 5:(strcol(2) eq 'square_taylor' ? err($4) : NaN) with linespoints lw 1.5 pt 4 ps 0.9 lc rgb '#8c564b' title 'square_taylor', \
     'integrator_work_precision.csv' using 5:(strcol(2) eq 'square_taylor' ? err($4) : NaN):7 with labels offset char 0.8,0.6 left font ',7' textcolor rgb '#8c564b' noenhanced notitle, \
     'integrator_work_precision.csv' using 5:(strcol(2) eq 'square_dop853' ? err($4) : NaN) with linespoints lw 1.5 pt 6 ps 0.9 lc rgb '#e377c2' title 'square_dop853', \
     'integrator_work_precision.csv' using 5:(strcol(2) eq 'square_dop853' ? err($4) : NaN):7 with labels offset char 0.8,0.6 left font ',7' textcolor rgb '#e377c2' noenhanced notitle, \
     'integrator_work_precision.csv' using 5:(strcol(2) eq 'square_dopri5' ? err($4) : NaN) with linespoints lw 1.5 pt 8 ps 0.9 lc rgb '#7f7f7f' title 'square_dopri5', \
     'integrator_work_precision.csv' using 5:(strcol(2) eq 'square_dopri5' ? err($4) : NaN):7 with labels offset char 0.8,0.6 left font ',7' textcolor rgb '#7f7f7f' noenhanced notitle, \
     'integrator_work_precision.csv' using 5:(strcol(2) eq 'fig11_gsl_rk8pd' ? err($4) : NaN) with linespoints lw 1.5 pt 10 ps 0.9 lc rgb '#bcbd22' title 'fig11_gsl_rk8pd', \
     'integrator_work_precision.csv' using 5:(strcol(2) eq 'fig11_gsl_rk8pd' ? err($4) : NaN):7 with labels offset char 0.8,0.6 left font ',7' textcolor rgb '#bcbd22' noenhanced notitle, \
     'integrator_work_precision.csv' using 5:(strcol(1) eq '1e-10' ? err($4) : NaN) with points pt 6 ps 2.4 lw 2 lc rgb 'black' title 'quench default (1e-10)'
