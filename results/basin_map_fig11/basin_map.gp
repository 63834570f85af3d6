# Basin-stability map: per (D_T, v0) cell the fraction of initial conditions reaching the counted states (colour 0 ... 1); red marks, averaging's unstable D_T range at each v0.
# Scene: basin_map_fig11 - Basin-stability map of Fig. 11's system: D_T x v0, triangle, R_T = 10
# Data: basin_map.csv (D_T,v0,points,reached_count,reached_fraction,reached_standard_error,stopped, then <state>_fraction per state), basin_map_averaging.csv (v0,D_T_lo,D_T_hi) (written by quench). Restyle freely, then rerun: gnuplot basin_map.gp
set terminal pngcairo size 900,700 enhanced font 'Sans,10'
set output 'basin_map.png'
set datafile separator ','
set datafile missing ''
set grid
set title 'Basin-stability map of Fig. 11''s system: D_T x v0, triangle, R_T = 10' noenhanced
set xlabel 'dither amplitude D_T'
set ylabel 'belt speed v_0'
set xrange [-0.5:16.5]
set yrange [0.35000000000000003:1.6500000000000001]
set cbrange [0:1]
set cblabel 'fraction reached: steady_sliding, dither_locked_stick, decaying' noenhanced
set palette defined (0 '#440154', 0.5 '#21918c', 1 '#fde725')
set key outside bottom center horizontal noenhanced
set grid front
plot 'basin_map.csv' skip 1 using 1:2:5 with image notitle, \
     'basin_map_averaging.csv' skip 1 using 2:1 with points pt 7 ps 0.8 lc rgb '#e41a1c' title 'averaging: D < 0 from D_T', \
     'basin_map_averaging.csv' skip 1 using 3:1 with points pt 6 ps 0.8 lc rgb '#e41a1c' title 'averaging: D < 0 up to D_T'
