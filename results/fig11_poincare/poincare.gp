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
set xrange [0.28894471237951563:0.29254555756998724]
set yrange [-0.0017628025707148677:0.0017553039519661233]
plot 'poincare.csv' using (($1 == 0 && $5 >= 1600) ? $6 : NaN):(($1 == 0 && $5 >= 1600) ? $7 : NaN) with points pt 7 ps 0.3 lc 2
set title 'triangle, D_T = 4.5, v0 = 1' noenhanced
set xrange [-0.42038542242345095:1.011010888052986]
set yrange [-1.108924230580812:0.3959091999178426]
plot 'poincare.csv' using (($1 == 1 && $5 >= 1600) ? $6 : NaN):(($1 == 1 && $5 >= 1600) ? $7 : NaN) with points pt 7 ps 0.3 lc 2
set title 'triangle, D_T = 8, v0 = 1' noenhanced
set xrange [-0.11870883667393872:0.70701994068368]
set yrange [-1.0654231466503907:-0.20305417226265843]
plot 'poincare.csv' using (($1 == 2 && $5 >= 1600) ? $6 : NaN):(($1 == 2 && $5 >= 1600) ? $7 : NaN) with points pt 7 ps 0.3 lc 2
set title 'triangle, D_T = 14, v0 = 1' noenhanced
set xrange [0.19515100881439937:0.19715100881714442]
set yrange [-1.1113819902022095:-1.1091614467651778]
plot 'poincare.csv' using (($1 == 3 && $5 >= 1600) ? $6 : NaN):(($1 == 3 && $5 >= 1600) ? $7 : NaN) with points pt 7 ps 0.3 lc 2
unset multiplot
