#!/usr/bin/env bash
# The artificial viscosity's effect on the transom (issue 19, item 3): collects finished transom runs
# (one per alpha and Froude number, e.g. `sph_omp --case transom_fn2 --alpha 0.05 --output DIR`) into
#   OUT/alpha_study.csv   one row per run: Fn_T, alpha, Re_eff, a1/T (window halves), max RMS/T,
#                         lambda/lambda0 (halves), the dry fraction, the mean wetted height / T, the
#                         bottom's mean gap / T, the run's folder
#   OUT/alpha_study.png   a1/T, max RMS/T, lambda/lambda0 and the dry fraction against alpha, per Fn_T
#
#   bash scripts/alpha_study.sh OUT RUN_DIR...
set -euo pipefail
out=${1:?usage: alpha_study.sh OUT RUN_DIR...}
shift
[ $# -gt 0 ] || { echo "alpha_study: no run folders given" >&2; exit 2; }
mkdir -p "$out"
csv="$out/alpha_study.csv"
metric() { awk -F, -v k="$2" '$1==k {print $2}' "$1/metrics.csv"; }
echo "froude,alpha,re_eff,a1_over_T,a1_first_half_over_T,a1_second_half_over_T,max_rms_over_T,lambda_over_lambda0,lambda_first_half_over_lambda0,lambda_second_half_over_lambda0,dry_fraction,mean_wetted_height_over_T,bottom_mean_gap_over_T,run" >"$csv"
for dir in "$@"; do
    for f in metrics.csv config.toml; do
        [ -f "$dir/$f" ] || { echo "alpha_study: $dir/$f not found (not a finished transom run)" >&2; exit 1; }
    done
    alpha=$(awk -F' = ' '$1=="alpha" {print $2}' "$dir/config.toml")
    re=$(grep -o 'effective Reynolds number U T / nu = [0-9.e+]*' "$dir/config.toml" | awk '{print $NF}')
    row="$(metric "$dir" froude),$alpha,$re"
    for c in a1_over_T a1_first_half_over_T a1_second_half_over_T max_rms_over_T lambda_over_lambda0 \
        lambda_first_half_over_lambda0 lambda_second_half_over_lambda0 dry_fraction mean_wetted_height_over_T \
        bottom_mean_gap_over_T; do
        row="$row,$(metric "$dir" "$c")"
    done
    echo "$row,$dir" >>"$csv"
done
sort -t, -k1,1g -k2,2g -o "$csv.body" <(tail -n +2 "$csv")
{ head -n 1 "$csv"; cat "$csv.body"; } >"$csv.sorted" && mv "$csv.sorted" "$csv" && rm "$csv.body"
column -s, -t "$csv"
command -v gnuplot >/dev/null || { echo "alpha_study: gnuplot not installed: no PNG (apt-get install gnuplot-nox)"; exit 0; }
froudes=$(tail -n +2 "$csv" | cut -d, -f1 | sort -gu | tr '\n' ' ')
plots() { # plots Y [LOW HIGH]: one series per Fn_T
    local sep="" k=0
    for fn in $froudes; do
        k=$((k + 1))
        if [ $# -eq 3 ]; then
            printf "%s'%s' using (\$1==%s ? \$2 : 1/0):%s:%s:%s with yerrorbars pt 7 lc %d title 'Fn_T = %s', '' using (\$1==%s ? \$2 : 1/0):%s with lines lc %d notitle" \
                "$sep" "$csv" "$fn" "$1" "$2" "$3" "$k" "$fn" "$fn" "$1" "$k"
        else
            printf "%s'%s' using (\$1==%s ? \$2 : 1/0):%s with linespoints pt 7 lc %d title 'Fn_T = %s'" "$sep" "$csv" "$fn" "$1" "$k" "$fn"
        fi
        sep=", "
    done
}
gnuplot <<GP
set termoption noenhanced
set terminal pngcairo size 1100,900
set datafile separator ','
set output '$out/alpha_study.png'
set multiplot layout 2,2 title 'Transom against the artificial viscosity alpha (bars: the window halves)'
set grid
set logscale x
set xlabel 'alpha'
set key top left
set ylabel 'a1 / T'
plot $(plots 4 5 6)
set ylabel 'max RMS(eta) / T'
plot $(plots 7)
set ylabel 'lambda / lambda0'
plot $(plots 8 9 10)
set ylabel 'transom dry fraction'
set yrange [0:*]
plot $(plots 11)
unset multiplot
GP
echo "alpha_study: $csv, $out/alpha_study.png"
