# The finite-R_T objective against R_T at K = 8 for the optimum, averaging's optimum and the three shapes (dashed: averaging's value).
# Scene: finite_rt_decreasing - Finite-R_T design, decreasing law, belt speeds 0.4-1.2
# Data: finite_rt.csv (written by quench). Restyle freely, then rerun: gnuplot finite_rt.gp
set terminal pngcairo size 1000,840 enhanced font 'Sans,10'
set output 'finite_rt.png'
set datafile separator ','
set datafile missing ''
set grid
set datafile separator ','
set logscale x
set xlabel 'R_T'
set ylabel 'objective (a_T)'
set key outside right noenhanced
set multiplot layout 2,1
set title 'unit_peak, K = 8' noenhanced
plot 'finite_rt.csv' every ::1 using 2:((strcol(1) eq 'unit_peak' && strcol(4) eq 'optimum' && $3 == 8) ? $5 : NaN) with linespoints lw 3 pt 7 lc rgb 'black' title 'optimum', \
     'finite_rt.csv' every ::1 using 2:((strcol(1) eq 'unit_peak' && strcol(4) eq 'optimum' && $3 == 8) ? $6 : NaN) with lines dt 2 lc rgb 'gray' notitle, \
     'finite_rt.csv' every ::1 using 2:((strcol(1) eq 'unit_peak' && strcol(4) eq 'averaging_optimum' && $3 == 8) ? $5 : NaN) with linespoints lw 2 dt 4 pt 6 lc rgb '#1f77b4' title 'averaging_optimum', \
     'finite_rt.csv' every ::1 using 2:((strcol(1) eq 'unit_peak' && strcol(4) eq 'averaging_optimum' && $3 == 8) ? $6 : NaN) with lines dt 2 lc rgb 'gray' notitle, \
     'finite_rt.csv' every ::1 using 2:((strcol(1) eq 'unit_peak' && strcol(4) eq 'square' && $3 == 8) ? $5 : NaN) with linespoints lw 2 pt 5 lc rgb '#d62728' title 'square', \
     'finite_rt.csv' every ::1 using 2:((strcol(1) eq 'unit_peak' && strcol(4) eq 'square' && $3 == 8) ? $6 : NaN) with lines dt 2 lc rgb 'gray' notitle, \
     'finite_rt.csv' every ::1 using 2:((strcol(1) eq 'unit_peak' && strcol(4) eq 'sine' && $3 == 8) ? $5 : NaN) with linespoints lw 2 pt 9 lc rgb '#2ca02c' title 'sine', \
     'finite_rt.csv' every ::1 using 2:((strcol(1) eq 'unit_peak' && strcol(4) eq 'sine' && $3 == 8) ? $6 : NaN) with lines dt 2 lc rgb 'gray' notitle, \
     'finite_rt.csv' every ::1 using 2:((strcol(1) eq 'unit_peak' && strcol(4) eq 'triangle' && $3 == 8) ? $5 : NaN) with linespoints lw 2 pt 11 lc rgb '#9467bd' title 'triangle', \
     'finite_rt.csv' every ::1 using 2:((strcol(1) eq 'unit_peak' && strcol(4) eq 'triangle' && $3 == 8) ? $6 : NaN) with lines dt 2 lc rgb 'gray' notitle
set title 'unit_rms, K = 8' noenhanced
plot 'finite_rt.csv' every ::1 using 2:((strcol(1) eq 'unit_rms' && strcol(4) eq 'optimum' && $3 == 8) ? $5 : NaN) with linespoints lw 3 pt 7 lc rgb 'black' title 'optimum', \
     'finite_rt.csv' every ::1 using 2:((strcol(1) eq 'unit_rms' && strcol(4) eq 'optimum' && $3 == 8) ? $6 : NaN) with lines dt 2 lc rgb 'gray' notitle, \
     'finite_rt.csv' every ::1 using 2:((strcol(1) eq 'unit_rms' && strcol(4) eq 'averaging_optimum' && $3 == 8) ? $5 : NaN) with linespoints lw 2 dt 4 pt 6 lc rgb '#1f77b4' title 'averaging_optimum', \
     'finite_rt.csv' every ::1 using 2:((strcol(1) eq 'unit_rms' && strcol(4) eq 'averaging_optimum' && $3 == 8) ? $6 : NaN) with lines dt 2 lc rgb 'gray' notitle, \
     'finite_rt.csv' every ::1 using 2:((strcol(1) eq 'unit_rms' && strcol(4) eq 'square' && $3 == 8) ? $5 : NaN) with linespoints lw 2 pt 5 lc rgb '#d62728' title 'square', \
     'finite_rt.csv' every ::1 using 2:((strcol(1) eq 'unit_rms' && strcol(4) eq 'square' && $3 == 8) ? $6 : NaN) with lines dt 2 lc rgb 'gray' notitle, \
     'finite_rt.csv' every ::1 using 2:((strcol(1) eq 'unit_rms' && strcol(4) eq 'sine' && $3 == 8) ? $5 : NaN) with linespoints lw 2 pt 9 lc rgb '#2ca02c' title 'sine', \
     'finite_rt.csv' every ::1 using 2:((strcol(1) eq 'unit_rms' && strcol(4) eq 'sine' && $3 == 8) ? $6 : NaN) with lines dt 2 lc rgb 'gray' notitle, \
     'finite_rt.csv' every ::1 using 2:((strcol(1) eq 'unit_rms' && strcol(4) eq 'triangle' && $3 == 8) ? $5 : NaN) with linespoints lw 2 pt 11 lc rgb '#9467bd' title 'triangle', \
     'finite_rt.csv' every ::1 using 2:((strcol(1) eq 'unit_rms' && strcol(4) eq 'triangle' && $3 == 8) ? $6 : NaN) with lines dt 2 lc rgb 'gray' notitle
unset multiplot
