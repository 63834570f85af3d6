# Convergence of the simulated stability boundary in a_T to averaging's as R_T grows: |simulated - averaging| per interval end against R_T (log-log), error bars from the growth-rate fit, and a reference slope -2 (error ~ 1/R_T^2).
# Scene: opt_verify - Least dither strength over belt speeds 0.4-1.2, verified by simulation at v0 = 1.2
# Data: optimize_verify.csv (waveform,v0,R_T,interval,sim_lo,sim_hi,avg_lo,avg_hi,error_lo,error_hi,sim_lo_uncertainty,sim_hi_uncertainty; the seconds column goes to timings.json) (written by quench). Restyle freely, then rerun: gnuplot optimize_verify.gp
set terminal pngcairo size 900,600 enhanced font 'Sans,10'
set output 'optimize_verify.png'
set datafile separator ','
set datafile missing ''
set grid
set title 'Least dither strength over belt speeds 0.4-1.2, verified by simulation at v0 = 1.2: simulated boundary vs averaging' noenhanced
set xlabel 'dither frequency ratio R_T'
set ylabel '|simulated - averaging| boundary in a_T'
set logscale xy
set format y '10^{%L}'
set key top right noenhanced box opaque
set xrange [8:62.5]
set xtics (10, 20, 50)
stats 'optimize_verify.csv' using ($9 != 0 ? log(abs($9)) + 2*log($3) : NaN) nooutput
C = exp(STATS_mean)
plot 'optimize_verify.csv' using 3:((strcol(1) eq 'optimum K=8' && abs($2 - 1.2) < 1e-12 && $4 == 1) && $9 != 0 ? abs($9) : NaN) with linespoints lw 1.5 pt 7 lc 1 title 'optimum K=8, lower end a_T = 0.514991', \
     'optimize_verify.csv' using 3:((strcol(1) eq 'optimum K=8' && abs($2 - 1.2) < 1e-12 && $4 == 1) && $9 != 0 ? abs($9) : NaN):11 with yerrorbars pt 7 lc 1 notitle, \
     'optimize_verify.csv' using 3:((strcol(1) eq 'optimum K=8' && abs($2 - 1.2) < 1e-12 && $4 == 1) && $10 != 0 ? abs($10) : NaN) with linespoints lw 1.5 pt 6 lc 2 title 'optimum K=8, upper end a_T = 0.773794', \
     'optimize_verify.csv' using 3:((strcol(1) eq 'optimum K=8' && abs($2 - 1.2) < 1e-12 && $4 == 1) && $10 != 0 ? abs($10) : NaN):12 with yerrorbars pt 6 lc 2 notitle, \
     'optimize_verify.csv' using 3:((strcol(1) eq 'sine' && abs($2 - 1.2) < 1e-12 && $4 == 1) && $9 != 0 ? abs($9) : NaN) with linespoints lw 1.5 pt 7 lc 3 title 'sine, lower end a_T = 0.493989', \
     'optimize_verify.csv' using 3:((strcol(1) eq 'sine' && abs($2 - 1.2) < 1e-12 && $4 == 1) && $9 != 0 ? abs($9) : NaN):11 with yerrorbars pt 7 lc 3 notitle, \
     'optimize_verify.csv' using 3:((strcol(1) eq 'sine' && abs($2 - 1.2) < 1e-12 && $4 == 1) && $10 != 0 ? abs($10) : NaN) with linespoints lw 1.5 pt 6 lc 4 title 'sine, upper end a_T = 0.848528', \
     'optimize_verify.csv' using 3:((strcol(1) eq 'sine' && abs($2 - 1.2) < 1e-12 && $4 == 1) && $10 != 0 ? abs($10) : NaN):12 with yerrorbars pt 6 lc 4 notitle, \
     'optimize_verify.csv' using 3:((strcol(1) eq 'triangle' && abs($2 - 1.2) < 1e-12 && $4 == 1) && $9 != 0 ? abs($9) : NaN) with linespoints lw 1.5 pt 7 lc 5 title 'triangle, lower end a_T = 0.502462', \
     'optimize_verify.csv' using 3:((strcol(1) eq 'triangle' && abs($2 - 1.2) < 1e-12 && $4 == 1) && $9 != 0 ? abs($9) : NaN):11 with yerrorbars pt 7 lc 5 notitle, \
     'optimize_verify.csv' using 3:((strcol(1) eq 'triangle' && abs($2 - 1.2) < 1e-12 && $4 == 1) && $10 != 0 ? abs($10) : NaN) with linespoints lw 1.5 pt 6 lc 6 title 'triangle, upper end a_T = 0.882126', \
     'optimize_verify.csv' using 3:((strcol(1) eq 'triangle' && abs($2 - 1.2) < 1e-12 && $4 == 1) && $10 != 0 ? abs($10) : NaN):12 with yerrorbars pt 6 lc 6 notitle, \
     'optimize_verify.csv' using 3:((strcol(1) eq 'square' && abs($2 - 1.2) < 1e-12 && $4 == 1) && $9 != 0 ? abs($9) : NaN) with linespoints lw 1.5 pt 7 lc 7 title 'square, lower end a_T = 0.521536', \
     'optimize_verify.csv' using 3:((strcol(1) eq 'square' && abs($2 - 1.2) < 1e-12 && $4 == 1) && $9 != 0 ? abs($9) : NaN):11 with yerrorbars pt 7 lc 7 notitle, \
     'optimize_verify.csv' using 3:((strcol(1) eq 'square' && abs($2 - 1.2) < 1e-12 && $4 == 1) && $10 != 0 ? abs($10) : NaN) with linespoints lw 1.5 pt 6 lc 8 title 'square, upper end a_T = 0.763944', \
     'optimize_verify.csv' using 3:((strcol(1) eq 'square' && abs($2 - 1.2) < 1e-12 && $4 == 1) && $10 != 0 ? abs($10) : NaN):12 with yerrorbars pt 6 lc 8 notitle, \
     C*x**-2 with lines dt 2 lw 1 lc rgb 'gray30' title 'slope -2'
