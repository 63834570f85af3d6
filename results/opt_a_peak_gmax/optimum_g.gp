# Optimal waveforms g(t) over one period for the largest K, against the exact square and sine of the same normalisation.
# Scene: opt_a_peak_gmax - Optimal G_max with K harmonics, unit peak
# Data: waveforms.csv (K,t,g,G) (written by quench). Restyle freely, then rerun: gnuplot optimum_g.gp
set terminal pngcairo size 900,600 enhanced font 'Sans,10'
set output 'optimum_g.png'
set datafile separator ','
set datafile missing ''
set grid
set title 'Optimal G_max with K harmonics, unit peak (unit_peak)' noenhanced
set xlabel 't'
set ylabel 'g(t)'
set xrange [0:2*pi]
set samples 2001
set key outside right noenhanced
plot 1*sgn(sin(x)) with lines lw 1 lc rgb 'gray40' dt 2 title 'square', \
     1*sin(x) with lines lw 1 lc rgb 'gray60' dt 3 title 'sine', \
     'waveforms.csv' using 2:($1 == 24 ? $3 : NaN) with lines lw 1.5 lt 1 title 'optimum K = 24', \
     'waveforms.csv' using 2:($1 == 32 ? $3 : NaN) with lines lw 1.5 lt 2 title 'optimum K = 32', \
     'waveforms.csv' using 2:($1 == 48 ? $3 : NaN) with lines lw 1.5 lt 3 title 'optimum K = 48', \
     'waveforms.csv' using 2:($1 == 64 ? $3 : NaN) with lines lw 1.5 lt 4 title 'optimum K = 64'
