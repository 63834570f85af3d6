# Effective friction mu_bar(v) (13): one panel per waveform, one curve per a_T.
# Scene: fig6_decreasing_friction - Fig. 6: effective friction, decreasing law (4)
# Data: friction_curves.csv (waveform,a_T,v,mu_bar,slope) (written by quench). Restyle freely, then rerun: gnuplot friction_curves.gp
set terminal pngcairo size 900,760 enhanced font 'Sans,10'
set output 'friction_curves.png'
set datafile separator ','
set datafile missing ''
set grid
set xlabel 'slow slip velocity v'
set ylabel 'effective friction {/:Italic μ̄}(v)'
set key top left font ',8'
set multiplot layout 2,2 title 'Fig. 6: effective friction, decreasing law (4)' noenhanced
set title 'sine' noenhanced
plot 'friction_curves.csv' using 3:((strcol(1) eq 'sine' && strcol(2) eq '0') ? $4 : NaN) with lines lt 1 lw 1.5 title 'a_T = 0', \
     'friction_curves.csv' using 3:((strcol(1) eq 'sine' && strcol(2) eq '0.05') ? $4 : NaN) with lines lt 2 lw 1.5 title 'a_T = 0.05', \
     'friction_curves.csv' using 3:((strcol(1) eq 'sine' && strcol(2) eq '0.1') ? $4 : NaN) with lines lt 3 lw 1.5 title 'a_T = 0.1', \
     'friction_curves.csv' using 3:((strcol(1) eq 'sine' && strcol(2) eq '0.15000000000000002') ? $4 : NaN) with lines lt 4 lw 1.5 title 'a_T = 0.15', \
     'friction_curves.csv' using 3:((strcol(1) eq 'sine' && strcol(2) eq '0.2') ? $4 : NaN) with lines lt 5 lw 1.5 title 'a_T = 0.2'
set title 'triangle' noenhanced
plot 'friction_curves.csv' using 3:((strcol(1) eq 'triangle' && strcol(2) eq '0') ? $4 : NaN) with lines lt 1 lw 1.5 title 'a_T = 0', \
     'friction_curves.csv' using 3:((strcol(1) eq 'triangle' && strcol(2) eq '0.05') ? $4 : NaN) with lines lt 2 lw 1.5 title 'a_T = 0.05', \
     'friction_curves.csv' using 3:((strcol(1) eq 'triangle' && strcol(2) eq '0.1') ? $4 : NaN) with lines lt 3 lw 1.5 title 'a_T = 0.1', \
     'friction_curves.csv' using 3:((strcol(1) eq 'triangle' && strcol(2) eq '0.15000000000000002') ? $4 : NaN) with lines lt 4 lw 1.5 title 'a_T = 0.15', \
     'friction_curves.csv' using 3:((strcol(1) eq 'triangle' && strcol(2) eq '0.2') ? $4 : NaN) with lines lt 5 lw 1.5 title 'a_T = 0.2'
set title 'square' noenhanced
plot 'friction_curves.csv' using 3:((strcol(1) eq 'square' && strcol(2) eq '0') ? $4 : NaN) with lines lt 1 lw 1.5 title 'a_T = 0', \
     'friction_curves.csv' using 3:((strcol(1) eq 'square' && strcol(2) eq '0.05') ? $4 : NaN) with lines lt 2 lw 1.5 title 'a_T = 0.05', \
     'friction_curves.csv' using 3:((strcol(1) eq 'square' && strcol(2) eq '0.1') ? $4 : NaN) with lines lt 3 lw 1.5 title 'a_T = 0.1', \
     'friction_curves.csv' using 3:((strcol(1) eq 'square' && strcol(2) eq '0.15000000000000002') ? $4 : NaN) with lines lt 4 lw 1.5 title 'a_T = 0.15', \
     'friction_curves.csv' using 3:((strcol(1) eq 'square' && strcol(2) eq '0.2') ? $4 : NaN) with lines lt 5 lw 1.5 title 'a_T = 0.2'
unset multiplot
