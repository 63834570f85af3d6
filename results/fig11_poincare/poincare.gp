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
set xrange [0.287683528318304:0.293778628080018]
set yrange [-0.002969735766728436:0.002950381764631943]
plot 'poincare.csv' using (($1 == 0 && $5 >= 1600) ? $6 : NaN):(($1 == 0 && $5 >= 1600) ? $7 : NaN) with points pt 7 ps 0.3 lc 2
set title 'triangle, D_T = 4.5, v0 = 1' noenhanced
set xrange [-0.4203854224231275:1.0110108880391042]
set yrange [-1.1089242305786442:0.3959091999161453]
plot 'poincare.csv' using (($1 == 1 && $5 >= 1600) ? $6 : NaN):(($1 == 1 && $5 >= 1600) ? $7 : NaN) with points pt 7 ps 0.3 lc 2
set title 'triangle, D_T = 8, v0 = 1' noenhanced
set xrange [-0.1187088366743645:0.7070199406811895]
set yrange [-1.0654231466496142:-0.20305417226293251]
plot 'poincare.csv' using (($1 == 2 && $5 >= 1600) ? $6 : NaN):(($1 == 2 && $5 >= 1600) ? $7 : NaN) with points pt 7 ps 0.3 lc 2
set title 'triangle, D_T = 14, v0 = 1' noenhanced
set xrange [0.1951510088652302:0.19715100886574394]
set yrange [-1.1113819902032571:-1.109161446766229]
plot 'poincare.csv' using (($1 == 3 && $5 >= 1600) ? $6 : NaN):(($1 == 3 && $5 >= 1600) ? $7 : NaN) with points pt 7 ps 0.3 lc 2
unset multiplot
