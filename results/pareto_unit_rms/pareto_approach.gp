# Each moment objective's optimum against K: its relative distance to the K -> infinity limit.
# Scene: pareto_unit_rms - Pareto front of (G_max, <G^2>), unit rms
# Data: pareto_marks.csv (kind,label,K,...,excess) (written by quench). Restyle freely, then rerun: gnuplot pareto_approach.gp
set terminal pngcairo size 900,600 enhanced font 'Sans,10'
set output 'pareto_approach.png'
set datafile separator ','
set datafile missing ''
set grid
set title 'Pareto front of (G_max, <G^2>), unit rms: optima approach their K -> inf limits' noenhanced
set xlabel 'harmonics {/:Italic K}'
set ylabel '|optimum - limit| / |limit|'
set logscale xy
set key outside right noenhanced
set datafile separator ','
plot 'pareto_marks.csv' using (strcol(1) eq 'optimum' && strcol(2) eq 'gmax' && $8 > 0 ? $3 : NaN):8 with linespoints lw 1.5 pt 5 title 'gmax', \
     'pareto_marks.csv' using (strcol(1) eq 'optimum' && strcol(2) eq 'g2' && $8 > 0 ? $3 : NaN):8 with linespoints lw 1.5 pt 9 title 'g2', \
     'pareto_marks.csv' using (strcol(1) eq 'optimum' && strcol(2) eq 'stribeck_area' && $8 > 0 ? $3 : NaN):8 with linespoints lw 1.5 pt 11 title 'stribeck_area', \
     'pareto_marks.csv' using (strcol(1) eq 'optimum' && strcol(2) eq 'full_quench' && $8 > 0 ? $3 : NaN):8 with linespoints lw 1.5 pt 13 title 'full_quench'
