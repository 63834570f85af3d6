# Optimal waveforms g(t) over one period, one curve per K, against the exact square and sine of the same normalisation.
# Scene: opt_c_rms_gmax - Optimal G_max with K harmonics, unit rms
# Data: waveforms.csv (K,t,g; G as well with full_data) (written by quench). Restyle freely, then rerun: gnuplot optimum_g.gp
set terminal pngcairo size 900,600 enhanced font 'Sans,10'
set output 'optimum_g.png'
set datafile separator ','
set datafile missing ''
set grid
set title 'Optimal G_max with K harmonics, unit rms (unit_rms)' noenhanced
set xlabel '{/:Italic t}'
set ylabel '{/:Italic g}({/:Italic t})'
set xrange [0:2*pi]
set samples 2001
set key outside right noenhanced
set palette defined (0 '#1f3b99', 0.5 '#2ca02c', 1 '#d62728')
unset colorbox
plot 1*sgn(sin(x)) with lines lw 1 lc rgb 'gray40' dt 2 title 'square', \
     1.414213562373095*sin(x) with lines lw 1 lc rgb 'gray60' dt 3 title 'sine', \
     'waveforms.csv' using 2:($1 == 1 ? $3 : NaN) with lines lw 1.5 lc palette frac 0 title 'optimum K = 1', \
     'waveforms.csv' using 2:($1 == 2 ? $3 : NaN) with lines lw 1.5 lc palette frac 0.09090909090909091 title 'optimum K = 2', \
     'waveforms.csv' using 2:($1 == 3 ? $3 : NaN) with lines lw 1.5 lc palette frac 0.18181818181818182 title 'optimum K = 3', \
     'waveforms.csv' using 2:($1 == 4 ? $3 : NaN) with lines lw 1.5 lc palette frac 0.2727272727272727 title 'optimum K = 4', \
     'waveforms.csv' using 2:($1 == 6 ? $3 : NaN) with lines lw 1.5 lc palette frac 0.36363636363636365 title 'optimum K = 6', \
     'waveforms.csv' using 2:($1 == 8 ? $3 : NaN) with lines lw 1.5 lc palette frac 0.45454545454545453 title 'optimum K = 8', \
     'waveforms.csv' using 2:($1 == 12 ? $3 : NaN) with lines lw 1.5 lc palette frac 0.5454545454545454 title 'optimum K = 12', \
     'waveforms.csv' using 2:($1 == 16 ? $3 : NaN) with lines lw 1.5 lc palette frac 0.6363636363636364 title 'optimum K = 16', \
     'waveforms.csv' using 2:($1 == 24 ? $3 : NaN) with lines lw 1.5 lc palette frac 0.7272727272727273 title 'optimum K = 24', \
     'waveforms.csv' using 2:($1 == 32 ? $3 : NaN) with lines lw 1.5 lc palette frac 0.8181818181818182 title 'optimum K = 32', \
     'waveforms.csv' using 2:($1 == 48 ? $3 : NaN) with lines lw 1.5 lc palette frac 0.9090909090909091 title 'optimum K = 48', \
     'waveforms.csv' using 2:($1 == 64 ? $3 : NaN) with lines lw 1.5 lc palette frac 1 title 'optimum K = 64'
