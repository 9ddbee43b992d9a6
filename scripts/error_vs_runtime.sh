#!/usr/bin/env bash
# Error against run time (VALIDATION.md section 6): runs the validation cases at several resolutions,
# and the dam break at several c0 factors and CFL numbers, then writes
#   OUT/error_vs_runtime.csv   one row per run and error metric
#   OUT/error_vs_time.png      log error against log wall time
#   OUT/error_vs_work.png      log error against log particle-steps (machine independent)
# and prints the observed order of convergence between successive resolutions.
#
#   bash scripts/error_vs_runtime.sh [--quick] [--transom] [--plot-only] [--exe PATH] [OUT]
#
# --quick: two or three coarse resolutions, and exit 1 unless every error falls as the resolution rises
#          (the CTest test `error_vs_runtime_quick`);
# --plot-only: redraw the two plots from OUT/error_vs_runtime.csv of an earlier run, run nothing;
# --transom: also the transom at T/dx = 2, 3, 4 (Fn_T = 2.5; about an hour on 2 cores; the environment
#            variables TRANSOM_RESOLUTIONS and TRANSOM_END_TIME change the resolutions and the end time;
#            a transom run the health monitor stops is reported and left out, the finest completed run
#            is the reference).
# Errors: hydrostatic tank, RMS of (p - rho0 g (H - y)) / (rho0 g H) in the interior; dam break, the RMS
# relative front error against Martin & Moyce (which is no convergence reference: see VALIDATION.md),
# and the RMS of Z(T) against the finest run (self-convergence) at the table's 15 times; transom,
# |lambda/lambda0 - finest| and |a1/T - finest|, and each run against the physical bounds of
# VALIDATION.md section 3 (lambda/lambda0 in [0.75, 1.05], a1/T in [0.5, 2], steepness <= 0.141).
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
quick=0
transom=0
plot_only=0
exe="$here/../build/sph_omp"
out=""
while [ $# -gt 0 ]; do
    case $1 in
    --quick) quick=1 ;;
    --transom) transom=1 ;;
    --plot-only) plot_only=1 ;;
    --exe) exe=$2; shift ;;
    *) out=$1 ;;
    esac
    shift
done
out=${out:-runs/error_vs_runtime}
threads=${OMP_NUM_THREADS:-2}
export OMP_NUM_THREADS=$threads
mkdir -p "$out"
csv="$out/error_vs_runtime.csv"

# run NAME KNOB RES C0F CFL ARGS...: one run into $out/NAME; echoes its summary line's figures.
run() {
    local name=$1 knob=$2 res=$3 c0f=$4 cfl=$5
    shift 5
    local dir="$out/$name"
    "$exe" --resolution "$res" --c0-factor "$c0f" --cfl "$cfl" --output "$dir" "$@" >"$dir.log" 2>&1 ||
        { echo "error_vs_runtime: run $name failed: $(tail -n 1 "$dir.log")" >&2; exit 2; }
    # summary: N particles, S steps, W s wall ...
    awk '/^summary:/ {print $2, $4, $6}' "$dir.log"
}

row() { # row CASE KNOB RES C0F CFL "N S W" METRIC ERROR
    local n s w
    read -r n s w <<<"$6"
    echo "$1,$2,$3,$4,$5,$n,$s,$((n * s)),$w,$threads,$7,$8" >>"$csv"
}

# The dam-break front Z at the 15 times T of Martin & Moyce's table, linearly interpolated.
front_at_table() {
    awk -F, 'NR == FNR { if (FNR > 1) { T[++n] = $1; Z[n] = $2 } next }
        { for (k = 1; k < n; ++k) if (T[k] <= $1 && $1 <= T[k + 1]) {
              w = (T[k + 1] > T[k]) ? ($1 - T[k]) / (T[k + 1] - T[k]) : 0; print Z[k] + w * (Z[k + 1] - Z[k]); break } }' \
        "$1" <(printf '%s\n' 0.41 0.84 1.19 1.43 1.63 1.83 1.98 2.20 2.32 2.51 2.65 2.83 2.98 3.11 3.33)
}

absdiff() { # |x - y|, nan if either is missing (the run ended before its window)
    awk -v x="$1" -v y="$2" 'BEGIN { if (x == "nan" || y == "nan") print "nan"; else { d = x - y; print d < 0 ? -d : d } }'
}

rms_difference() { # two files of numbers, line by line
    paste "$1" "$2" | awk '{ d = $1 - $2; s += d * d; n++ } END { printf "%.6g\n", sqrt(s / n) }'
}

# The work-precision plots from $csv (gnuplot; skipped without it).
plot_figures() {
    command -v gnuplot >/dev/null || { echo "gnuplot not found: no plots"; return 0; }
    for axis in time work; do
        col=9
        label="wall time [s] ($threads threads)"
        if [ $axis = work ]; then col=8; label="particle-steps"; fi
        gnuplot <<EOF
set terminal pngcairo size 800,700
set output "$out/error_vs_$axis.png"
set datafile separator ","
set logscale xy
set xlabel "$label"
set ylabel "error"
set key below
set grid
# The reference's own uncertainty (VALIDATION.md sections 2 and 6): digitisations of Martin & Moyce's
# table differ by 5-10% late in the run, so a relative front error inside this band is within it.
set object 1 rect from graph 0, first 0.05 to graph 1, first 0.10 behind fc rgb "#e6e6e6" fillstyle solid noborder
set label 1 "Martin and Moyce: digitisations differ by 5-10%" at graph 0.02, first 0.056 font ",9"
plot "< awk -F, '\$1==\"hydrostatic_tank\" && \$2==\"resolution\"' $csv" using $col:12 with linespoints title "tank: pressure RMS / (rho0 g H)", \
 "< awk -F, '\$1==\"dam_break\" && \$2==\"resolution\" && \$11==\"front_vs_finest\"' $csv" using $col:12 with linespoints title "dam break: Z vs finest run", \
 "< awk -F, '\$1==\"dam_break\" && \$2==\"resolution\" && \$11==\"front_vs_experiment\"' $csv" using $col:12 with linespoints title "dam break: Z vs experiment (rel.)", \
 "< awk -F, '\$1==\"dam_break\" && \$2==\"c0_factor\"' $csv" using $col:12 with points pt 7 title "dam break a/dx=40: c0 factor 10, 20, 40", \
 "< awk -F, '\$1==\"dam_break\" && \$2==\"cfl\"' $csv" using $col:12 with points pt 5 title "dam break a/dx=40: CFL 0.1, 0.2, 0.3", \
 "< awk -F, '\$1==\"transom_fn2.5\" && \$11==\"lambda_vs_finest\"' $csv" using $col:12 with linespoints title "transom: lambda/lambda0 vs finest", \
 "< awk -F, '\$1==\"transom_fn2.5\" && \$11==\"a1_vs_finest\"' $csv" using $col:12 with linespoints title "transom: a1/T vs finest"
EOF
    done
    echo "plots: $out/error_vs_time.png, $out/error_vs_work.png"
}

if [ $plot_only -eq 1 ]; then # redraw the plots of an earlier run's table
    [ -f "$csv" ] || { echo "error_vs_runtime: no $csv to plot" >&2; exit 2; }
    threads=$(awk -F, 'NR == 2 { print $10 }' "$csv") # the runs' thread count, for the axis label
    plot_figures
    exit 0
fi
echo "case,knob,resolution,c0_factor,cfl,particles,steps,particle_steps,wall_s,threads,metric,error" >"$csv"

if [ $quick -eq 1 ]; then
    tank_res="10 20"
    dam_res="10 20 40"
    c0_factors=""
    cfls=""
else
    tank_res="10 15 20 30 40"
    dam_res="10 20 40 60 80"
    c0_factors="10 20 40"
    cfls="0.1 0.2 0.3"
fi

echo "hydrostatic tank: H/dx = $tank_res"
for r in $tank_res; do
    fig=$(run "tank_$r" resolution "$r" 10 0.2 --case hydrostatic_tank)
    err=$(awk '/^hydrostatic pressure error/ {print $NF}' "$out/tank_$r.log")
    row hydrostatic_tank resolution "$r" 10 0.2 "$fig" pressure_rms "$err"
done

echo "dam break: a/dx = $dam_res"
finest=${dam_res##* }
for r in $dam_res; do
    fig=$(run "dam_$r" resolution "$r" 10 0.2 --case dam_break)
    err=$(grep -o 'RMS relative = [0-9.e+-]*' "$out/dam_$r.log" | awk '{print $4}')
    row dam_break resolution "$r" 10 0.2 "$fig" front_vs_experiment "$err"
    front_at_table "$out/dam_$r/front.csv" >"$out/dam_$r.table"
done
for r in $dam_res; do
    [ "$r" = "$finest" ] && continue
    fig=$(awk '/^summary:/ {print $2, $4, $6}' "$out/dam_$r.log")
    row dam_break resolution "$r" 10 0.2 "$fig" front_vs_finest "$(rms_difference "$out/dam_$r.table" "$out/dam_$finest.table")"
done
for f in $c0_factors; do
    fig=$(run "dam_c0_$f" c0_factor 40 "$f" 0.2 --case dam_break)
    err=$(grep -o 'RMS relative = [0-9.e+-]*' "$out/dam_c0_$f.log" | awk '{print $4}')
    row dam_break c0_factor 40 "$f" 0.2 "$fig" front_vs_experiment "$err"
done
for c in $cfls; do
    fig=$(run "dam_cfl_$c" cfl 40 10 "$c" --case dam_break)
    err=$(grep -o 'RMS relative = [0-9.e+-]*' "$out/dam_cfl_$c.log" | awk '{print $4}')
    row dam_break cfl 40 10 "$c" "$fig" front_vs_experiment "$err"
done

if [ $transom -eq 1 ]; then
    transom_res=${TRANSOM_RESOLUTIONS:-2 3 4} # the last is the reference
    echo "transom Fn_T = 2.5: T/dx = $transom_res"
    # A transom run the health monitor stops is reported and left out; the others go on.
    transom_done=""
    for r in $transom_res; do
        if ! fig=$( (run "transom_$r" resolution "$r" 10 0.2 --case transom_fn2.5 ${TRANSOM_END_TIME:+--end-time $TRANSOM_END_TIME}) 2>&1); then
            echo "  T/dx = $r left out: $fig" >&2
            continue
        fi
        awk -F, '$1 == "lambda_over_lambda0" { l = $2 } $1 == "a1_over_T" { a = $2 } END { print (l == "" ? "nan" : l), (a == "" ? "nan" : a) }' \
            "$out/transom_$r/metrics.csv" >"$out/transom_$r.metrics"
        echo "$fig" >"$out/transom_$r.fig"
        transom_done="$transom_done $r"
    done
    # The physical bounds of VALIDATION.md section 3, for every completed run.
    for r in $transom_done; do
        awk -F, -v r="$r" '{ m[$1] = $2 } END {
            l = m["lambda_over_lambda0"]; a = m["a1_over_T"]; s = m["steepness"]
            ok = (l != "" && l >= 0.75 && l <= 1.05 && a != "" && a >= 0.5 && a <= 2 && s != "" && s <= 0.141)
            printf "  T/dx = %s: lambda/lambda0 %s in [0.75, 1.05], a1/T %s in [0.5, 2], steepness %s <= 0.141: %s\n",
                r, l, a, s, ok ? "within the physical bounds" : "OUTSIDE the physical bounds" }' \
            "$out/transom_$r/metrics.csv"
    done
    transom_finest=${transom_done##* }
    [ -n "$transom_finest" ] && read -r lf af <"$out/transom_$transom_finest.metrics"
    for r in $transom_done; do
        [ "$r" = "$transom_finest" ] && continue
        read -r l a <"$out/transom_$r.metrics"
        fig=$(cat "$out/transom_$r.fig")
        row transom_fn2.5 resolution "$r" 10 0.2 "$fig" lambda_vs_finest "$(absdiff "$l" "$lf")"
        row transom_fn2.5 resolution "$r" 10 0.2 "$fig" a1_vs_finest "$(absdiff "$a" "$af")"
    done
fi

# Observed order between successive resolutions of each (case, metric): p = log(e1/e2) / log(r2/r1).
echo
echo "observed order of convergence (error ~ dx^p) between successive resolutions:"
falls=1
while IFS=, read -r cs metric; do
    awk -F, -v cs="$cs" -v m="$metric" '$1 == cs && $2 == "resolution" && $11 == m { print $3, $12 }' "$csv" |
        sort -n >"$out/.series"
    line=$(awk '{ r[NR] = $1; e[NR] = $2 } END {
        s = ""; for (k = 2; k <= NR; ++k) {
            p = (e[k] > 0 && e[k - 1] > 0) ? log(e[k - 1] / e[k]) / log(r[k] / r[k - 1]) : 0
            s = s sprintf("  %g->%g: error %.4g -> %.4g, p = %.2f", r[k - 1], r[k], e[k - 1], e[k], p) }
        print s }' "$out/.series")
    echo "$cs $metric:$line"
    # The quick check: every error falls as the resolution rises (not the experiment comparison,
    # which VALIDATION.md says is no convergence reference).
    if [ "$metric" != front_vs_experiment ] &&
        ! awk 'NR > 1 && $2 >= prev { bad = 1 } { prev = $2 } END { exit bad }' "$out/.series"; then
        falls=0
        echo "  ERROR DOES NOT FALL: $cs $metric"
    fi
done < <(awk -F, 'NR > 1 && $2 == "resolution" { print $1 "," $11 }' "$csv" | sort -u)
rm -f "$out/.series"

plot_figures
echo "table: $csv"
[ $quick -eq 0 ] || [ $falls -eq 1 ]
