# docs/accuracy.png: true error vs median time, one curve per solver case.
set terminal pngcairo size 1100,700 font "sans,11"
set output "docs/accuracy.png"
set datafile separator ","
set logscale xy
set format x "10^{%L}"
set format y "10^{%L}"
set xlabel "median wall time per call [s]"
set ylabel "true error (relative for alpha, absolute for chi)"
set title "buckle: what accuracy costs (tol = 1e-2 ... 1e-14, one point per decade)"
set key outside right top
set grid
floor(x) = (x < 1e-17 ? 1e-17 : x)
cases = system("tail -n +2 bench/results/accuracy.csv | cut -d, -f1,2 | uniq | tr ' ' '_' ")
plot for [c in cases] "bench/results/accuracy.csv" \
     using (strcol(1).",".strcol(2) eq system("echo ".c." | tr '_' ' '") ? $6 : NaN):(floor($4)) \
     with linespoints title system("echo ".c." | tr '_' ' '")
