# Optimal objective against the bandwidth K (log x), with the exact shapes' values.
# Scene: robust_required_strength - Robust least dither strength over Stribeck and decreasing laws, v_m 0.15-0.25
# Data: comparison.csv (K,optimum,sine,triangle,square) (written by quench). Restyle freely, then rerun: gnuplot optimize_convergence.gp
set terminal pngcairo size 900,600 enhanced font 'Sans,10'
set output 'optimize_convergence.png'
set datafile separator ','
set datafile missing ''
set grid
set title 'Robust least dither strength over Stribeck and decreasing laws, v_m 0.15-0.25' noenhanced
set xlabel 'harmonics {/:Italic K}'
set ylabel 'required strength max_{v_0} {/:Italic a}*(v_0)'
set logscale x
set key outside right top noenhanced
plot 'comparison.csv' using 1:2 with linespoints lw 2 pt 7 title 'optimum', \
     'comparison.csv' using 1:3 with lines dt 2 lw 1 title 'exact sine', \
     'comparison.csv' using 1:4 with lines dt 3 lw 1 title 'exact triangle', \
     'comparison.csv' using 1:5 with lines dt 4 lw 1 title 'exact square'
