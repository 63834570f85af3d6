# The (G_max, <G^2>) Pareto front per K, the exact shapes and each moment objective's optimum.
# Scene: pareto_unit_peak - Pareto front of (G_max, <G^2>), unit peak
# Data: pareto.csv, pareto_marks.csv, pareto_limit.csv (written by quench). Restyle freely, then rerun: gnuplot pareto_front.gp
set terminal pngcairo size 1000,650 enhanced font 'Sans,10'
set output 'pareto_front.png'
set datafile separator ','
set datafile missing ''
set grid
set title 'Pareto front of (G_max, <G^2>), unit peak' noenhanced
set xlabel '{/:Italic G}_{max}'
set ylabel '<{/:Italic G}^2>'
set key outside right noenhanced
set datafile separator ','
set palette defined (0 '#1f3b99', 0.5 '#2ca02c', 1 '#d62728')
unset colorbox
plot 'pareto_marks.csv' using (strcol(1) eq 'shape' ? $4 : NaN):5 with points pt 7 ps 1.5 lc rgb 'black' title 'exact shapes', \
     '' using (strcol(1) eq 'shape' ? $4 : NaN):5:2 with labels offset 1.5,0.8 notitle, \
     'pareto.csv' using ($1 == 2 ? $4 : NaN):5 with lines lw 2 lc palette frac 0 title 'front K = 2', \
     'pareto.csv' using ($1 == 4 ? $4 : NaN):5 with lines lw 2 lc palette frac 0.25 title 'front K = 4', \
     'pareto.csv' using ($1 == 8 ? $4 : NaN):5 with lines lw 2 lc palette frac 0.5 title 'front K = 8', \
     'pareto.csv' using ($1 == 16 ? $4 : NaN):5 with lines lw 2 lc palette frac 0.75 title 'front K = 16', \
     'pareto.csv' using ($1 == 32 ? $4 : NaN):5 with lines lw 2 lc palette frac 1 title 'front K = 32', \
     'pareto_limit.csv' using 1:2 with points pt 6 ps 2 lc rgb 'black' title 'K = inf (square)', \
     'pareto_marks.csv' using (strcol(1) eq 'optimum' && strcol(2) eq 'gmax' ? $4 : NaN):5 with points pt 5 ps 1.3 lc rgb 'gray20' title 'optimum gmax', \
     'pareto_marks.csv' using (strcol(1) eq 'optimum' && strcol(2) eq 'g2' ? $4 : NaN):5 with points pt 9 ps 1.3 lc rgb 'gray20' title 'optimum g2', \
     'pareto_marks.csv' using (strcol(1) eq 'optimum' && strcol(2) eq 'stribeck_area' ? $4 : NaN):5 with points pt 11 ps 1.3 lc rgb 'gray20' title 'optimum stribeck_area', \
     'pareto_marks.csv' using (strcol(1) eq 'optimum' && strcol(2) eq 'full_quench' ? $4 : NaN):5 with points pt 13 ps 1.3 lc rgb 'gray20' title 'optimum full_quench'
