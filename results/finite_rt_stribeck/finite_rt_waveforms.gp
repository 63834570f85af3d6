# The optimal waveforms at K = 8 over one period at each R_T (solid), beside averaging's optimum (black, dashed).
# Scene: finite_rt_stribeck - Finite-R_T design, Stribeck law, belt speeds 0.02-0.17
# Data: finite_rt_waveforms.csv (written by quench). Restyle freely, then rerun: gnuplot finite_rt_waveforms.gp
set terminal pngcairo size 1000,840 enhanced font 'Sans,10'
set output 'finite_rt_waveforms.png'
set datafile separator ','
set datafile missing ''
set grid
set datafile separator ','
set xlabel 'phase R_T t'
set ylabel 'g'
set key outside right noenhanced
set multiplot layout 2,1
set title 'unit_peak' noenhanced
plot 'finite_rt_waveforms.csv' every ::1 using 4:((strcol(1) eq 'unit_peak' && strcol(3) eq 'optimum' && abs($2 - 2) < 1e-9) ? $5 : NaN) with lines lw 2 title 'R_T = 2', \
     'finite_rt_waveforms.csv' every ::1 using 4:((strcol(1) eq 'unit_peak' && strcol(3) eq 'optimum' && abs($2 - 5) < 1e-9) ? $5 : NaN) with lines lw 2 title 'R_T = 5', \
     'finite_rt_waveforms.csv' every ::1 using 4:((strcol(1) eq 'unit_peak' && strcol(3) eq 'optimum' && abs($2 - 20) < 1e-9) ? $5 : NaN) with lines lw 2 title 'R_T = 20', \
     'finite_rt_waveforms.csv' every ::1 using 4:((strcol(1) eq 'unit_peak' && strcol(3) eq 'averaging_optimum' && abs($2 - 20) < 1e-9) ? $5 : NaN) with lines dt 2 lw 2 lc 'black' title 'averaging optimum'
set title 'unit_rms' noenhanced
plot 'finite_rt_waveforms.csv' every ::1 using 4:((strcol(1) eq 'unit_rms' && strcol(3) eq 'optimum' && abs($2 - 2) < 1e-9) ? $5 : NaN) with lines lw 2 title 'R_T = 2', \
     'finite_rt_waveforms.csv' every ::1 using 4:((strcol(1) eq 'unit_rms' && strcol(3) eq 'optimum' && abs($2 - 5) < 1e-9) ? $5 : NaN) with lines lw 2 title 'R_T = 5', \
     'finite_rt_waveforms.csv' every ::1 using 4:((strcol(1) eq 'unit_rms' && strcol(3) eq 'optimum' && abs($2 - 20) < 1e-9) ? $5 : NaN) with lines lw 2 title 'R_T = 20', \
     'finite_rt_waveforms.csv' every ::1 using 4:((strcol(1) eq 'unit_rms' && strcol(3) eq 'averaging_optimum' && abs($2 - 20) < 1e-9) ? $5 : NaN) with lines dt 2 lw 2 lc 'black' title 'averaging optimum'
unset multiplot
