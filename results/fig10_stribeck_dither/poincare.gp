# Poincare section R_T t = 2 pi n: x_n vs x'_n, one panel per run (a point: steady; a closed orbit: oscillation), the transient skipped: only t >= 240, the tail the long-run verdict judges.
# Scene: fig10_stribeck_dither - Fig. 10: Stribeck, v0 = 0.05, D_T = 0.4, R_T = 10
# Data: poincare.csv (run,v0,waveform,D_T,t,x,v) (written by quench). Restyle freely, then rerun: gnuplot poincare.gp
set terminal pngcairo size 1200,600 enhanced font 'Sans,10'
set output 'poincare.png'
set datafile separator ','
set datafile missing ''
set grid
set xlabel '{/:Italic x}_n'
set ylabel "{/:Italic x}'_n"
unset key
set multiplot layout 2,2 title 'Fig. 10: Stribeck, v0 = 0.05, D_T = 0.4, R_T = 10: section t = 2 pi n / R_T (R_T = 10), t >= 240 (transient skipped)' noenhanced
set title 'undithered, v0 = 0.05' noenhanced
set xrange [0.14654766501525016:0.456247800871721]
set yrange [-0.15030540474494908:0.05953835260690234]
plot 'poincare.csv' using (($1 == 0 && $5 >= 240) ? $6 : NaN):(($1 == 0 && $5 >= 240) ? $7 : NaN) with points pt 7 ps 0.3 lc 2
set title 'triangle, D_T = 0.4, v0 = 0.05' noenhanced
set xrange [0.2585903727068274:0.3977725553793076]
set yrange [-0.09939768737183374:0.02507217911702371]
plot 'poincare.csv' using (($1 == 1 && $5 >= 240) ? $6 : NaN):(($1 == 1 && $5 >= 240) ? $7 : NaN) with points pt 7 ps 0.3 lc 2
set title 'sine, D_T = 0.4, v0 = 0.05' noenhanced
set xrange [0.30421351800691:0.38056211869526285]
set yrange [-0.0771833725296203:-0.008197117158542693]
plot 'poincare.csv' using (($1 == 2 && $5 >= 240) ? $6 : NaN):(($1 == 2 && $5 >= 240) ? $7 : NaN) with points pt 7 ps 0.3 lc 2
set title 'square, D_T = 0.4, v0 = 0.05' noenhanced
set xrange [0.3100476199500788:0.3120476199500891]
set yrange [-0.06307832648761266:-0.06107832648757579]
plot 'poincare.csv' using (($1 == 3 && $5 >= 240) ? $6 : NaN):(($1 == 3 && $5 >= 240) ? $7 : NaN) with points pt 7 ps 0.3 lc 2
unset multiplot
