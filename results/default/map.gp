# Unstable region {D < 0} of steady sliding: each band between its traced boundaries v_lo, v_hi (one curve per branch), shaded and keyed per waveform.
# Scene: default - Quick look: Stribeck friction, unit-amplitude sine, triangle and square dither
# Data: boundaries.csv (waveform,a_T,v_lo,v_hi,branch) (written by quench). Restyle freely, then rerun: gnuplot map.gp
set terminal pngcairo size 1000,600 enhanced font 'Sans,10'
set output 'map.png'
set datafile separator ','
set datafile missing ''
set grid
set title 'Quick look: Stribeck friction, unit-amplitude sine, triangle and square dither' noenhanced
set xlabel 'dither strength {/:Italic a_T}'
set ylabel 'belt speed {/:Italic v}_0'
set xrange [0:0.25]
set yrange [0:0.25]
set key outside right top noenhanced
plot 'boundaries.csv' using 2:((strcol(1) eq 'sine' && $5 == 0) ? $3 : NaN):4 with filledcurves fs transparent solid 0.15 lc 1 title 'unstable, sine', \
     'boundaries.csv' using 2:((strcol(1) eq 'sine' && $5 == 0) ? $3 : NaN) with lines lw 2 dt 1 lc 1 notitle, \
     'boundaries.csv' using 2:((strcol(1) eq 'sine' && $5 == 0) ? $4 : NaN) with lines lw 2 dt 1 lc 1 notitle, \
     'boundaries.csv' using 2:((strcol(1) eq 'triangle' && $5 == 0) ? $3 : NaN):4 with filledcurves fs transparent solid 0.15 lc 2 title 'unstable, triangle', \
     'boundaries.csv' using 2:((strcol(1) eq 'triangle' && $5 == 0) ? $3 : NaN) with lines lw 2 dt 2 lc 2 notitle, \
     'boundaries.csv' using 2:((strcol(1) eq 'triangle' && $5 == 0) ? $4 : NaN) with lines lw 2 dt 2 lc 2 notitle, \
     'boundaries.csv' using 2:((strcol(1) eq 'square' && $5 == 0) ? $3 : NaN):4 with filledcurves fs transparent solid 0.15 lc 3 title 'unstable, square', \
     'boundaries.csv' using 2:((strcol(1) eq 'square' && $5 == 0) ? $3 : NaN) with lines lw 2 dt 3 lc 3 notitle, \
     'boundaries.csv' using 2:((strcol(1) eq 'square' && $5 == 0) ? $4 : NaN) with lines lw 2 dt 3 lc 3 notitle
