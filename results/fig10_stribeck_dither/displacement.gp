# Displacement history x(t), one panel per run (as the paper's Fig. 10/11 top rows), all on one x scale.
# Scene: fig10_stribeck_dither - Fig. 10: Stribeck, v0 = 0.05, D_T = 0.4, R_T = 10
# Data: time_series.csv (run,v0,waveform,D_T,t,x,v) (written by quench). Restyle freely, then rerun: gnuplot displacement.gp
set terminal pngcairo size 1200,600 enhanced font 'Sans,10'
set output 'displacement.png'
set datafile separator ','
set datafile missing ''
set grid
set xlabel '{/:Italic t} (units of 1/{/Symbol w}_0)'
set ylabel '{/:Italic x}'
unset key
set yrange [-0.022115602939575214:0.46442766173107947]
set autoscale xfix
set multiplot layout 2,2 title 'Fig. 10: Stribeck, v0 = 0.05, D_T = 0.4, R_T = 10 (one x scale for all panels)' noenhanced
set title 'undithered, v0 = 0.05' noenhanced
plot 'time_series.csv' using 5:($1 == 0 ? $6 : NaN) with lines lw 1 lc 1
set title 'triangle, D_T = 0.4, v0 = 0.05' noenhanced
plot 'time_series.csv' using 5:($1 == 1 ? $6 : NaN) with lines lw 1 lc 1
set title 'sine, D_T = 0.4, v0 = 0.05' noenhanced
plot 'time_series.csv' using 5:($1 == 2 ? $6 : NaN) with lines lw 1 lc 1
set title 'square, D_T = 0.4, v0 = 0.05' noenhanced
plot 'time_series.csv' using 5:($1 == 3 ? $6 : NaN) with lines lw 1 lc 1
unset multiplot
