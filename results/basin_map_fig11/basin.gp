# Basin of attraction: every initial condition (x(0), x'(0)) coloured by its long-run state.
# Scene: basin_map_fig11 - Basin-stability map of Fig. 11's system: D_T x v0, triangle, R_T = 10
# Data: basin.csv (index,x,v,state,reached,spread,sticks_per_period) (written by quench). Restyle freely, then rerun: gnuplot basin.gp
set terminal pngcairo size 900,700 enhanced font 'Sans,10'
set output 'basin.png'
set datafile separator ','
set datafile missing ''
set grid
set title 'Basin-stability map of Fig. 11''s system: D_T x v0, triangle, R_T = 10' noenhanced
set xlabel 'x(0)'
set ylabel 'dx/dt(0)'
set xrange [-0.5:1]
set yrange [-1:1]
set key outside bottom center horizontal noenhanced
plot 'basin.csv' using 2:(strcol(4) eq 'pure_slip_oscillation' ? $3 : NaN) with points pt 7 ps 0.5 lc rgb '#ff7f0e' title 'pure_slip_oscillation 0.06 +- 0.024 (6)', \
     'basin.csv' using 2:(strcol(4) eq 'stick_slip_oscillation' ? $3 : NaN) with points pt 7 ps 0.5 lc rgb '#d62728' title 'stick_slip_oscillation 0.93 +- 0.026 (93)', \
     'basin.csv' using 2:(strcol(4) eq 'decaying' ? $3 : NaN) with points pt 7 ps 0.5 lc rgb '#9467bd' title 'decaying 0.01 +- 0.0099 (1)'
