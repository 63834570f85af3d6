# Convergence of the simulated stability boundary in a_T to averaging's as R_T grows: |simulated - averaging| per interval end against R_T (log-log), error bars from the growth-rate fit, and a reference slope -2 (error ~ 1/R_T^2).
# Scene: robust_required_strength - Robust least dither strength over Stribeck and decreasing laws, v_m 0.15-0.25
# Data: optimize_verify.csv (waveform,v0,R_T,interval,sim_lo,sim_hi,avg_lo,avg_hi,error_lo,error_hi,sim_lo_uncertainty,sim_hi_uncertainty; the seconds column goes to timings.json) (written by quench). Restyle freely, then rerun: gnuplot optimize_verify.gp
set terminal pngcairo size 900,600 enhanced font 'Sans,10'
set output 'optimize_verify.png'
set datafile separator ','
set datafile missing ''
set grid
set title 'Robust least dither strength over Stribeck and decreasing laws, v_m 0.15-0.25: simulated boundary vs averaging' noenhanced
set xlabel 'dither frequency ratio R_T'
set ylabel '|simulated - averaging| boundary in a_T'
set logscale xy
set format y '10^{%L}'
set key top right noenhanced box opaque
set xrange [8:62.5]
set xtics (10, 20, 50)
stats 'optimize_verify.csv' using ($10 != 0 ? log(abs($10)) + 2*log($3) : NaN) nooutput
C = exp(STATS_mean)
plot 'optimize_verify.csv' using 3:((strcol(1) eq 'robust K=8' && abs($2 - 0.17) < 1e-12 && $4 == 1) && $10 != 0 ? abs($10) : NaN) with linespoints lw 1.5 pt 6 lc 1 title 'robust K=8, upper end a_T = 0.109621', \
     'optimize_verify.csv' using 3:((strcol(1) eq 'robust K=8' && abs($2 - 0.17) < 1e-12 && $4 == 1) && $10 != 0 ? abs($10) : NaN):12 with yerrorbars pt 6 lc 1 notitle, \
     'optimize_verify.csv' using 3:((strcol(1) eq 'nominal K=8' && abs($2 - 0.17) < 1e-12 && $4 == 1) && $10 != 0 ? abs($10) : NaN) with linespoints lw 1.5 pt 6 lc 2 title 'nominal K=8, upper end a_T = 0.11619', \
     'optimize_verify.csv' using 3:((strcol(1) eq 'nominal K=8' && abs($2 - 0.17) < 1e-12 && $4 == 1) && $10 != 0 ? abs($10) : NaN):12 with yerrorbars pt 6 lc 2 notitle, \
     C*x**-2 with lines dt 2 lw 1 lc rgb 'gray30' title 'slope -2'
