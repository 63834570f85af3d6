# Every scenario's objective at the nominal and at the robust optimum (largest K): the robust one lowers the worst case.
# Scene: robust_required_strength - Robust least dither strength over Stribeck and decreasing laws, v_m 0.15-0.25
# Data: robust.csv (K,scenario,label,nominal_optimum,robust_optimum) (written by quench). Restyle freely, then rerun: gnuplot robust.gp
set terminal pngcairo size 1000,600 enhanced font 'Sans,10'
set output 'robust.png'
set datafile separator ','
set datafile missing ''
set grid
set title 'Robust least dither strength over Stribeck and decreasing laws, v_m 0.15-0.25, K = 8' noenhanced
set datafile separator ','
set xlabel 'scenario'
set ylabel 'required_strength' noenhanced
set key outside top center horizontal noenhanced
set bmargin 8
set xtics rotate by -20 noenhanced font ',7'
set offsets 0.5,0.5,0,0
plot 'robust.csv' using 2:($1 == 8 ? $4 : NaN):xticlabels(3) with linespoints lw 1.5 pt 7 title 'nominal optimum', \
     '' using 2:($1 == 8 ? $5 : NaN) with linespoints lw 2 pt 5 title 'robust optimum'
