# Displacement history x(t), one panel per run (as the paper's Fig. 10/11 top rows), all on one x scale.
# Scene: fig11_decreasing_triangle - Fig. 11: decreasing law, v0 = 1, triangle, R_T = 10, D_T sweep
# Data: time_series.csv (run,v0,waveform,D_T,t,x,v) (written by quench). Restyle freely, then rerun: gnuplot displacement.gp
set terminal pngcairo size 1200,900 enhanced font 'Sans,10'
set output 'displacement.png'
set datafile separator ','
set datafile missing ''
set grid
set xlabel '{/:Italic t} (units of 1/{/Symbol w}_0)'
set ylabel '{/:Italic x}'
unset key
set yrange [-0.36629201008026435:0.9545804173448187]
set autoscale xfix
set multiplot layout 3,2 title 'Fig. 11: decreasing law, v0 = 1, triangle, R_T = 10, D_T sweep (one x scale for all panels)' noenhanced
set title 'undithered, v0 = 1' noenhanced
plot 'time_series.csv' using 5:($1 == 0 ? $6 : NaN) with lines lw 1 lc 1
set title 'triangle, D_T = 3, v0 = 1' noenhanced
plot 'time_series.csv' using 5:($1 == 6 ? $6 : NaN) with lines lw 1 lc 1
set title 'triangle, D_T = 6, v0 = 1' noenhanced
plot 'time_series.csv' using 5:($1 == 12 ? $6 : NaN) with lines lw 1 lc 1
set title 'triangle, D_T = 9.5, v0 = 1' noenhanced
plot 'time_series.csv' using 5:($1 == 19 ? $6 : NaN) with lines lw 1 lc 1
set title 'triangle, D_T = 12.5, v0 = 1' noenhanced
plot 'time_series.csv' using 5:($1 == 25 ? $6 : NaN) with lines lw 1 lc 1
set title 'triangle, D_T = 16, v0 = 1' noenhanced
plot 'time_series.csv' using 5:($1 == 32 ? $6 : NaN) with lines lw 1 lc 1
unset multiplot
