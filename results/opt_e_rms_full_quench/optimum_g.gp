# Optimal waveforms g(t) over one period for the largest K, against the exact square and sine of the same normalisation.
# Scene: opt_e_rms_full_quench - Optimal full_quench, Stribeck law, unit rms
# Data: waveforms.csv (K,t,g,G) (written by quench). Restyle freely, then rerun: gnuplot optimum_g.gp
set terminal pngcairo size 900,600 enhanced font 'Sans,10'
set output 'optimum_g.png'
set datafile separator ','
set datafile missing ''
set grid
set title 'Optimal full_quench, Stribeck law, unit rms (unit_rms)' noenhanced
set xlabel 't'
set ylabel 'g(t)'
set xrange [0:2*pi]
set samples 2001
set key outside right noenhanced
plot 1*sgn(sin(x)) with lines lw 1 lc rgb 'gray40' dt 2 title 'square', \
     1.414213562373095*sin(x) with lines lw 1 lc rgb 'gray60' dt 3 title 'sine', \
     'waveforms.csv' using 2:($1 == 4 ? $3 : NaN) with lines lw 1.5 lt 1 title 'optimum K = 4', \
     'waveforms.csv' using 2:($1 == 8 ? $3 : NaN) with lines lw 1.5 lt 2 title 'optimum K = 8', \
     'waveforms.csv' using 2:($1 == 16 ? $3 : NaN) with lines lw 1.5 lt 3 title 'optimum K = 16', \
     'waveforms.csv' using 2:($1 == 32 ? $3 : NaN) with lines lw 1.5 lt 4 title 'optimum K = 32'
