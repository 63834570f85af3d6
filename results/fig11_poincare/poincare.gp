# Poincare section R_T t = 2 pi n: x_n vs x'_n, one panel per run (a point: steady; a closed orbit: oscillation), the transient skipped: only t >= 1600, the tail the long-run verdict judges.
# Scene: fig11_poincare - Fig. 11: histories and Poincare sections, D_T = 0, 4.5, 8, 14
# Data: poincare.csv (run,v0,waveform,D_T,t,x,v) (written by quench). Restyle freely, then rerun: gnuplot poincare.gp
set terminal pngcairo size 1200,600 enhanced font 'Sans,10'
set output 'poincare.png'
set datafile separator ','
set datafile missing ''
set grid
set xlabel '{/:Italic x}_n'
set ylabel "{/:Italic x}'_n"
unset key
set multiplot layout 2,2 title 'Fig. 11: histories and Poincare sections, D_T = 0, 4.5, 8, 14: section t = 2 pi n / R_T (R_T = 10), t >= 1600 (transient skipped)' noenhanced
set title 'undithered, v0 = 1' noenhanced
set xrange [0.28768352831836314:0.2937786280799649]
set yrange [-0.0029697357666363293:0.002950381764542138]
plot 'poincare.csv' using (($1 == 0 && $5 >= 1600) ? $6 : NaN):(($1 == 0 && $5 >= 1600) ? $7 : NaN) with points pt 7 ps 0.3 lc 2
set title 'triangle, D_T = 4.5, v0 = 1' noenhanced
set xrange [-0.42038542242345145:1.0110108880529973]
set yrange [-1.1089242305808724:0.39590919991784546]
plot 'poincare.csv' using (($1 == 1 && $5 >= 1600) ? $6 : NaN):(($1 == 1 && $5 >= 1600) ? $7 : NaN) with points pt 7 ps 0.3 lc 2
set title 'triangle, D_T = 8, v0 = 1' noenhanced
set xrange [-0.1187088366739404:0.7070199406837153]
set yrange [-1.0654231466503907:-0.20305417226265843]
plot 'poincare.csv' using (($1 == 2 && $5 >= 1600) ? $6 : NaN):(($1 == 2 && $5 >= 1600) ? $7 : NaN) with points pt 7 ps 0.3 lc 2
set title 'triangle, D_T = 14, v0 = 1' noenhanced
set xrange [0.19515100881439937:0.19715100882461703]
set yrange [-1.1113819902022821:-1.1091614467651776]
plot 'poincare.csv' using (($1 == 3 && $5 >= 1600) ? $6 : NaN):(($1 == 3 && $5 >= 1600) ? $7 : NaN) with points pt 7 ps 0.3 lc 2
unset multiplot
