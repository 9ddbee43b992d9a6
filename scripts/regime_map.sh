#!/usr/bin/env bash
# The transom's ventilation regime against the draft Froude number (issue 19, item 4): runs the case
# `transom` at Fn_T = 1.5, 1.75, 2, 2.25, 2.5, 2.75 and 3, two side by side on one thread each, and writes
#   OUT/regime_map.csv   one row per Fn_T: the dry fraction, the mean wetted height / T, a1 / T and
#                        lambda / lambda0 (each with its window halves), the bottom's wetted share and
#                        mean gap, the water's level ahead of the bow and the draft Froude number over T
#                        + that level (the held channel's afflux, the towed tank's surge:
#                        cases/transom/README.md), the run's particles, steps and wall time
#   OUT/regime_map.png   the dry fraction, the mean wetted height, a1 / T and lambda / lambda0 against Fn_T,
#                        the first two also against the Froude number the body meets
#
#   bash scripts/regime_map.sh [--exe PATH] [--froude "1.5 2 ..."] [--collect | --plot-only] [OUT]
#                              [-- RUN OPTIONS]
#
# OUT defaults to runs/regime_map. RUN OPTIONS go to every run (e.g. `-- --resolution 2 --window 1`
# for a cheaper map: the dry fraction is a near-field quantity; say which was used beside the figure).
# A run that fails is reported in the CSV with its last log line and left out of the plot; the script
# then exits 1. --collect builds the CSV and the PNG from runs already in OUT/fn_FN (with their logs
# OUT/fn_FN.log: runs made separately, or finished with --resume); --plot-only redraws the PNG from
# OUT/regime_map.csv. The dry fraction's halves are read back from each run's eta.csv by
# sph_transom_window (beside the executable).
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
exe="$here/../build/sph_omp"
froudes="1.5 1.75 2 2.25 2.5 2.75 3"
out=""
plot_only=0
collect=0
while [ $# -gt 0 ]; do
    case $1 in
    --exe) exe=$2; shift ;;
    --froude) froudes=$2; shift ;;
    --plot-only) plot_only=1 ;;
    --collect) collect=1 ;;
    --) shift; break ;;
    -*) echo "regime_map: unknown option '$1'" >&2; exit 2 ;;
    *) out=$1 ;;
    esac
    shift
done
run_options=("$@")
out=${out:-runs/regime_map}
mkdir -p "$out"
csv="$out/regime_map.csv"
columns=(dry_fraction mean_wetted_height_over_T a1_over_T a1_first_half_over_T a1_second_half_over_T
    lambda_over_lambda0 lambda_first_half_over_lambda0 lambda_second_half_over_lambda0
    bottom_wetted_fraction bottom_mean_gap_over_T max_fluid_in_body upstream_level_over_T effective_froude)
window_exe="$(dirname "$exe")/sph_transom_window"

metric() { awk -F, -v k="$2" '$1==k {print $2}' "$1/metrics.csv"; }
setting() { awk -F' = ' -v k="$2" '$1==k {print $2}' "$1/config.toml"; }

dry_halves() { # dry_halves DIR: the dry fraction over each half of the run's window, "first,second"
    local develop window
    develop=$(setting "$1" develop)
    window=$(setting "$1" window)
    "$window_exe" "$1" --window "$(awk -v w="$window" 'BEGIN {print w / 2}')" \
        --develop "$develop" "$(awk -v d="$develop" -v w="$window" 'BEGIN {print d + w / 2}')" |
        awk -F, 'NR == 1 {for (i = 1; i <= NF; i++) if ($i == "dry_fraction") c = i; next}
                 {v = v (NR > 2 ? "," : "") $c} END {print v}'
}

one_run() { # one_run FN: the run into OUT/fn_FN, its log beside it
    local dir="$out/fn_$1"
    rm -rf "$dir"
    OMP_NUM_THREADS=1 "$exe" --case transom --froude "$1" --output "$dir" "${run_options[@]}" >"$dir.log" 2>&1
}

if [ "$plot_only" = 0 ]; then
    [ -x "$window_exe" ] || { echo "regime_map: $window_exe not found (bash scripts/build.sh)" >&2; exit 2; }
    if [ "$collect" = 0 ]; then
        [ -x "$exe" ] || { echo "regime_map: $exe not found (bash scripts/build.sh)" >&2; exit 2; }
        echo "regime_map: Fn_T = $froudes, options: ${run_options[*]:-(the defaults)}, into $out"
        # Two at a time, one thread each.
        pending=($froudes)
        while [ ${#pending[@]} -gt 0 ]; do
            one_run "${pending[0]}" &
            first=$!
            second=""
            if [ ${#pending[@]} -gt 1 ]; then
                one_run "${pending[1]}" &
                second=$!
            fi
            wait "$first" || true
            [ -z "$second" ] || wait "$second" || true
            pending=("${pending[@]:2}")
        done
    fi
    header="froude,$(IFS=,; echo "${columns[*]}"),dry_fraction_first_half,dry_fraction_second_half"
    header="$header,particles,steps,wall_s,status"
    echo "$header" >"$csv"
    for fn in $froudes; do
        dir="$out/fn_$fn"
        if [ -f "$dir/metrics.csv" ] && [ "$(metric "$dir" window_samples)" != "0" ]; then
            row="$fn"
            for c in "${columns[@]}"; do row="$row,$(metric "$dir" "$c")"; done
            row="$row,$(dry_halves "$dir")"
            summary=$(awk '/^summary:/ {print $2 "," $4 "," $6}' "$dir.log")
            echo "$row,$summary,ok" >>"$csv"
        else
            if grep -q "^summary:" "$dir.log"; then
                reason="the run ended before the averaging window opened"
            else
                reason=$(tail -n 1 "$dir.log" | tr ',' ';')
            fi
            echo "$fn$(printf ',%.0s' "${columns[@]}"),,,,,,failed: $reason" >>"$csv"
        fi
    done
    column -s, -t "$csv"
fi

[ -f "$csv" ] || { echo "regime_map: $csv not found (run without --plot-only first)" >&2; exit 2; }
if ! grep -q ",ok$" "$csv"; then
    echo "regime_map: no run reached its averaging window: no PNG"
elif command -v gnuplot >/dev/null; then
    gnuplot <<GP
set termoption noenhanced
set terminal pngcairo size 1100,1250
set datafile separator ','
set output '$out/regime_map.png'
set multiplot layout 3,2 title 'Transom regime against Fn_T (bars: the window halves; open: against the Froude number the body meets)'
set grid
set xlabel 'Fn_T'
set key opaque box
ok(v) = strcol(20) eq 'ok' ? v : 1/0
lo(a, b) = a < b ? a : b
hi(a, b) = a > b ? a : b
set ylabel 'transom dry fraction'
set yrange [0:1]
set key bottom right
plot '$csv' using 1:(ok(\$2)):(lo(\$15, \$16)):(hi(\$15, \$16)) with yerrorbars pt 7 title 'towing speed (bars: the halves)', '' using 1:(ok(\$2)) with lines notitle, '' using (ok(\$14)):2 with points pt 6 title 'met'
set ylabel 'mean wetted height / T'
set yrange [0:*]
set key bottom left
plot '$csv' using 1:(ok(\$3)) with linespoints pt 7 title 'towing speed', '' using (ok(\$14)):3 with points pt 6 title 'met'
set key off
set ylabel 'a1 / T'
set yrange [*:*]
plot '$csv' using 1:(ok(\$4)):5:6 with yerrorbars pt 7, '' using 1:(ok(\$4)) with lines
set ylabel 'lambda / lambda0'
plot '$csv' using 1:(ok(\$7)):8:9 with yerrorbars pt 7, '' using 1:(ok(\$7)) with lines
set ylabel 'Fn_T met ahead of the bow'
set yrange [0:*]
plot '$csv' using 1:(ok(\$14)) with linespoints pt 7, x with lines dt 2
set ylabel 'level ahead of the bow / T'
plot '$csv' using 1:(ok(\$13)) with linespoints pt 7
unset multiplot
GP
    echo "regime_map: $csv, $out/regime_map.png"
else
    echo "regime_map: $csv (gnuplot not installed: no PNG; apt-get install gnuplot-nox)"
fi
! grep -q ",failed:" "$csv"
