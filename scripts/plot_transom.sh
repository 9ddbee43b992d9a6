#!/usr/bin/env bash
# Plots a transom run's wake (gnuplot-nox): mean and RMS profiles, and eta(xi, t) as a space-time picture.
# Usage: scripts/plot_transom.sh OUTPUT_DIR   (writes profile.png and eta_xt.png into it)
set -euo pipefail
dir=${1:?usage: plot_transom.sh OUTPUT_DIR}
for f in profile.csv eta_xt.dat metrics.csv; do
    [ -f "$dir/$f" ] || { echo "plot_transom: $dir/$f not found (run a transom case first)" >&2; exit 1; }
done
command -v gnuplot >/dev/null || { echo "plot_transom: gnuplot not installed (apt-get install gnuplot-nox)" >&2; exit 1; }
metric() { awk -F, -v k="$1" '$1==k {print $2}' "$dir/metrics.csv"; }
fn=$(metric froude)
res=$(metric resolution_T_over_dx)
if [ "$(metric window_samples)" = "0" ]; then
    echo "plot_transom: the run ended before the averaging window opened: no profile.png"
else
    gnuplot <<GP
set termoption noenhanced
set terminal pngcairo size 1100,700
set datafile separator ','
set output '$dir/profile.png'
set multiplot layout 2,1 title 'Transom wake, Fn_T = $fn, T/dx = $res: time statistics over the steady window'
set grid
set ylabel 'mean eta / T'
plot '$dir/profile.csv' using 3:4 with linespoints pt 7 ps 0.4 title 'mean elevation'
set ylabel 'RMS eta / T'
set xlabel 'xi / lambda0 (distance behind the transom)'
plot '$dir/profile.csv' using 3:5 with linespoints pt 7 ps 0.4 lc 2 title 'RMS of eta - mean'
unset multiplot
GP
fi
gnuplot 2>/dev/null <<GP
set termoption noenhanced
set terminal pngcairo size 1100,700
set output '$dir/eta_xt.png'
set title 'eta(xi, t) / T behind the transom, Fn_T = $fn, T/dx = $res'
set xlabel 'xi / lambda0'
set ylabel 't U / T'
set cblabel 'eta / T'
set palette defined (-2 'blue', 0 'white', 2 'red')
set cbrange [-1.5:1.5]
plot '$dir/eta_xt.dat' nonuniform matrix with image notitle
GP
echo "plot_transom: wrote the plots into $dir"
