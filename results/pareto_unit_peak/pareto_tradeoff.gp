# The trade-off along each front, G_max and <G^2> scaled by that front's largest values.
# Scene: pareto_unit_peak - Pareto front of (G_max, <G^2>), unit peak
# Data: pareto.csv (written by quench). Restyle freely, then rerun: gnuplot pareto_tradeoff.gp
set terminal pngcairo size 900,600 enhanced font 'Sans,10'
set output 'pareto_tradeoff.png'
set datafile separator ','
set datafile missing ''
set grid
set title 'Pareto front of (G_max, <G^2>), unit peak: trade-off per K' noenhanced
set xlabel '{/:Italic G}_{max} / its largest on the front'
set ylabel '<{/:Italic G}^2> / its largest on the front'
set key outside right noenhanced
set datafile separator ','
set palette defined (0 '#1f3b99', 0.5 '#2ca02c', 1 '#d62728')
unset colorbox
plot 'pareto.csv' using ($1 == 2 ? $6 : NaN):7 with linespoints lw 1.5 pt 7 ps 0.5 lc palette frac 0 title 'K = 2', \
     'pareto.csv' using ($1 == 4 ? $6 : NaN):7 with linespoints lw 1.5 pt 7 ps 0.5 lc palette frac 0.25 title 'K = 4', \
     'pareto.csv' using ($1 == 8 ? $6 : NaN):7 with linespoints lw 1.5 pt 7 ps 0.5 lc palette frac 0.5 title 'K = 8', \
     'pareto.csv' using ($1 == 16 ? $6 : NaN):7 with linespoints lw 1.5 pt 7 ps 0.5 lc palette frac 0.75 title 'K = 16', \
     'pareto.csv' using ($1 == 32 ? $6 : NaN):7 with linespoints lw 1.5 pt 7 ps 0.5 lc palette frac 1 title 'K = 32'
