# Convergence of the simulated stability boundary in a_T to averaging's as R_T grows: |simulated - averaging| per interval end against R_T (log-log), error bars from the growth-rate fit, and a reference slope -2 (error ~ 1/R_T^2).
# Scene: verify_convergence - Simulated stability boundary vs averaging, decreasing law, v0 = 1
# Data: verify.csv (waveform,v0,R_T,interval,sim_lo,sim_hi,avg_lo,avg_hi,error_lo,error_hi,sim_lo_uncertainty,sim_hi_uncertainty; the seconds column goes to timings.json) (written by quench). Restyle freely, then rerun: gnuplot verify.gp
set terminal pngcairo size 900,600 enhanced font 'Sans,10'
set output 'verify.png'
set datafile separator ','
set datafile missing ''
set grid
set title 'Simulated stability boundary vs averaging, decreasing law, v0 = 1' noenhanced
set xlabel 'dither frequency ratio R_T'
set ylabel '|simulated - averaging| boundary in a_T'
set logscale xy
set format y '10^{%L}'
set key top right noenhanced box opaque
set xrange [8:125]
set xtics (10, 20, 50, 100)
stats 'verify.csv' using ($9 != 0 ? log(abs($9)) + 2*log($3) : NaN) nooutput
C = exp(STATS_mean)
plot 'verify.csv' using 3:((strcol(1) eq 'sine' && abs($2 - 1) < 1e-12 && $4 == 1) && $9 != 0 ? abs($9) : NaN) with linespoints lw 1.5 pt 7 lc 1 title 'sine, lower end a_T = 0.447121', \
     'verify.csv' using 3:((strcol(1) eq 'sine' && abs($2 - 1) < 1e-12 && $4 == 1) && $9 != 0 ? abs($9) : NaN):11 with yerrorbars pt 7 lc 1 notitle, \
     'verify.csv' using 3:((strcol(1) eq 'sine' && abs($2 - 1) < 1e-12 && $4 == 1) && $10 != 0 ? abs($10) : NaN) with linespoints lw 1.5 pt 6 lc 2 title 'sine, upper end a_T = 1', \
     'verify.csv' using 3:((strcol(1) eq 'sine' && abs($2 - 1) < 1e-12 && $4 == 1) && $10 != 0 ? abs($10) : NaN):12 with yerrorbars pt 6 lc 2 notitle, \
     'verify.csv' using 3:((strcol(1) eq 'triangle' && abs($2 - 1) < 1e-12 && $4 == 1) && $9 != 0 ? abs($9) : NaN) with linespoints lw 1.5 pt 7 lc 3 title 'triangle, lower end a_T = 0.554363', \
     'verify.csv' using 3:((strcol(1) eq 'triangle' && abs($2 - 1) < 1e-12 && $4 == 1) && $9 != 0 ? abs($9) : NaN):11 with yerrorbars pt 7 lc 3 notitle, \
     'verify.csv' using 3:((strcol(1) eq 'triangle' && abs($2 - 1) < 1e-12 && $4 == 1) && $10 != 0 ? abs($10) : NaN) with linespoints lw 1.5 pt 6 lc 4 title 'triangle, upper end a_T = 1.27324', \
     'verify.csv' using 3:((strcol(1) eq 'triangle' && abs($2 - 1) < 1e-12 && $4 == 1) && $10 != 0 ? abs($10) : NaN):12 with yerrorbars pt 6 lc 4 notitle, \
     'verify.csv' using 3:((strcol(1) eq 'square' && abs($2 - 1) < 1e-12 && $4 == 1) && $9 != 0 ? abs($9) : NaN) with linespoints lw 1.5 pt 7 lc 5 title 'square, lower end a_T = 0.340496', \
     'verify.csv' using 3:((strcol(1) eq 'square' && abs($2 - 1) < 1e-12 && $4 == 1) && $9 != 0 ? abs($9) : NaN):11 with yerrorbars pt 7 lc 5 notitle, \
     'verify.csv' using 3:((strcol(1) eq 'square' && abs($2 - 1) < 1e-12 && $4 == 1) && $10 != 0 ? abs($10) : NaN) with linespoints lw 1.5 pt 6 lc 6 title 'square, upper end a_T = 0.63662', \
     'verify.csv' using 3:((strcol(1) eq 'square' && abs($2 - 1) < 1e-12 && $4 == 1) && $10 != 0 ? abs($10) : NaN):12 with yerrorbars pt 6 lc 6 notitle, \
     C*x**-2 with lines dt 2 lw 1 lc rgb 'gray30' title 'slope -2'
