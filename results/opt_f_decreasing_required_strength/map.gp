# Unstable region {D < 0} of steady sliding: traced boundaries v0_lo, v0_hi vs a_T, one colour per waveform.
# Scene: opt_f_decreasing_required_strength - Least dither strength over belt speeds 0.4-1.2, decreasing law, unit rms
# Data: boundaries.csv (waveform,a_T,v_lo,v_hi) (written by quench). Restyle freely, then rerun: gnuplot map.gp
set terminal pngcairo size 900,600 enhanced font 'Sans,10'
set output 'map.png'
set datafile separator ','
set datafile missing ''
set grid
set title 'Least dither strength over belt speeds 0.4-1.2, decreasing law, unit rms' noenhanced
set xlabel 'dither strength a_T'
set ylabel 'belt speed v_0'
set xrange [0:1.5]
set yrange [0:1.5]
set key top right noenhanced
plot 'boundaries.csv' using 2:(strcol(1) eq 'sine' ? $3 : NaN):4 with filledcurves fs transparent solid 0.12 lc 1 notitle, \
     'boundaries.csv' using 2:(strcol(1) eq 'sine' ? $3 : NaN) with lines lw 2 lc 1 title 'sine', \
     'boundaries.csv' using 2:(strcol(1) eq 'sine' ? $4 : NaN) with lines lw 2 lc 1 notitle, \
     'boundaries.csv' using 2:(strcol(1) eq 'triangle' ? $3 : NaN):4 with filledcurves fs transparent solid 0.12 lc 2 notitle, \
     'boundaries.csv' using 2:(strcol(1) eq 'triangle' ? $3 : NaN) with lines lw 2 lc 2 title 'triangle', \
     'boundaries.csv' using 2:(strcol(1) eq 'triangle' ? $4 : NaN) with lines lw 2 lc 2 notitle, \
     'boundaries.csv' using 2:(strcol(1) eq 'square' ? $3 : NaN):4 with filledcurves fs transparent solid 0.12 lc 3 notitle, \
     'boundaries.csv' using 2:(strcol(1) eq 'square' ? $3 : NaN) with lines lw 2 lc 3 title 'square', \
     'boundaries.csv' using 2:(strcol(1) eq 'square' ? $4 : NaN) with lines lw 2 lc 3 notitle, \
     'boundaries.csv' using 2:(strcol(1) eq 'optimum K=8' ? $3 : NaN):4 with filledcurves fs transparent solid 0.12 lc 4 notitle, \
     'boundaries.csv' using 2:(strcol(1) eq 'optimum K=8' ? $3 : NaN) with lines lw 2 lc 4 title 'optimum K=8', \
     'boundaries.csv' using 2:(strcol(1) eq 'optimum K=8' ? $4 : NaN) with lines lw 2 lc 4 notitle
