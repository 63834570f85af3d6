# Optimal objective against the bandwidth K (log x), with the exact shapes' values and the gap pi/2 - G_max (right axis).
# Scene: opt_a_peak_gmax - Optimal G_max with K harmonics, unit peak
# Data: comparison.csv (K,optimum,sine,triangle,square) (written by quench). Restyle freely, then rerun: gnuplot optimize_convergence.gp
set terminal pngcairo size 900,600 enhanced font 'Sans,10'
set output 'optimize_convergence.png'
set datafile separator ','
set datafile missing ''
set grid
set title 'Optimal G_max with K harmonics, unit peak' noenhanced
set xlabel 'harmonics {/:Italic K}'
set ylabel '{/:Italic G}_{max}'
set logscale x
set key outside right top noenhanced
set logscale y2
set y2label 'gap {/Symbol p}/2 - {/:Italic G}_{max}'
set y2tics
set ytics nomirror
plot 'comparison.csv' using 1:2 with linespoints lw 2 pt 7 title 'optimum', \
     'comparison.csv' using 1:3 with lines dt 2 lw 1 title 'exact sine', \
     'comparison.csv' using 1:4 with lines dt 3 lw 1 title 'exact triangle', \
     'comparison.csv' using 1:5 with lines dt 4 lw 1 title 'exact square', \
     'comparison.csv' using 1:((pi/2 - $2) > 0 ? pi/2 - $2 : NaN) axes x1y2 with linespoints lw 1.5 pt 6 title 'gap pi/2 - G_max'
