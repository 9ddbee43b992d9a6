#!/usr/bin/env bash
# Throughput benchmark (issue 5): the dam break and the transom at about 20,000, 100,000 and 500,000
# particles, at 1 and 2 threads, a fixed number of steps each (median of 3 blocks after warm-up steps).
# Writes OUT/benchmark.csv (one row per case, size and thread count: build/sph_benchmark's columns) and
# prints a table with the speed-up from 1 to 2 threads. Run it on an otherwise idle machine.
#   bash scripts/benchmark.sh [--quick] [--no-build] [--exe PATH] [OUT]   (default OUT: runs/benchmark)
# --quick: 20,000 particles only, few steps (checks that the benchmark runs; its figures are noisy).
# --exe: the sph_benchmark to run (default build/sph_benchmark; implies --no-build).
set -euo pipefail
cd "$(dirname "$0")/.."
quick=0
build=1
exe=build/sph_benchmark
out=runs/benchmark
while [[ $# -gt 0 ]]; do
    case "$1" in
        --quick) quick=1 ;;
        --no-build) build=0 ;;
        --exe) exe="$2"; build=0; shift ;;
        -*) echo "benchmark.sh: unknown option $1" >&2; exit 2 ;;
        *) out="$1" ;;
    esac
    shift
done
if [[ $build == 1 ]]; then
    bash scripts/install_deps.sh
    bash scripts/build.sh
fi
[[ -x $exe ]] || { echo "benchmark.sh: $exe not built" >&2; exit 1; }
mkdir -p "$out"
csv="$out/benchmark.csv"
rm -f "$csv"

# size : steps per timed block (about 10^7 particle-steps per block at the largest size)
if [[ $quick == 1 ]]; then
    sizes=("20000:5")
    warmup=2
    repeats=1
else
    sizes=("20000:200" "100000:60" "500000:20")
    warmup=10
    repeats=3
fi
# bench CASE SIZE:STEPS [ARGS...]: one size at 1 and 2 threads.
bench() {
    local case=$1 n=${2%%:*} steps=${2##*:}
    shift 2
    for threads in 1 2; do
        echo "benchmark: $case $*, $n particles, $threads thread(s), $repeats x $steps steps" >&2
        OMP_NUM_THREADS=$threads OMP_PROC_BIND=true "$exe" --case "$case" --particles "$n" \
            --steps "$steps" --warmup "$warmup" --repeats "$repeats" --csv "$csv" "$@" > /dev/null
    done
}
for case in dam_break transom_fn2.5; do
    for entry in "${sizes[@]}"; do bench "$case" "$entry"; done
done
# For comparison, the transom with the paper's dynamic boundary (no wall pass) at the largest size.
bench transom_fn2.5 "${sizes[-1]}" --boundary dynamic --boundary-floor on --wall-repulsion 0

# Levers, each as an interleaved A/B at the largest size on 2 threads (the machine drifts by up to 40%
# over minutes, so only a ratio measured this way is trusted): OUT/levers*.csv, and the medians and ratio.
ab_rounds=$([[ $quick == 1 ]] && echo 1 || echo 3)
ab_entry=${sizes[-1]}
# ab CSV OPTION A B [ARGS...]: rounds of OPTION A then OPTION B, each one run of the transom.
ab() {
    local csv=$1 option=$2 a=$3 b=$4
    shift 4
    rm -f "$csv"
    for round in $(seq "$ab_rounds"); do
        for value in "$a" "$b"; do
            echo "benchmark: A/B round $round, $option $value $*" >&2
            OMP_NUM_THREADS=2 OMP_PROC_BIND=true "$exe" --case transom_fn2.5 --particles "${ab_entry%%:*}" \
                --steps "${ab_entry##*:}" --warmup "$warmup" --repeats "$repeats" --csv "$csv" "$option" "$value" \
                "$@" > /dev/null
        done
    done
}
# ab_summary CSV CASE_A CASE_B TITLE: the medians of each side and the ratio of the step rates.
ab_summary() {
    awk -F, -v a="$2" -v b="$3" -v title="$4" '
NR == 1 { for (i = 1; i <= NF; ++i) col[$i] = i; next }
{ k = $col["case"]; n[k]++; pss[k, n[k]] = $col["particle_steps_per_s"]; ns[k, n[k]] = $col["ns_per_pair_core"] }
function med(arr, k, m,   i, j, t, v) {
    for (i = 1; i <= m; ++i) v[i] = arr[k, i]
    for (i = 1; i <= m; ++i) for (j = i + 1; j <= m; ++j) if (v[j] < v[i]) { t = v[i]; v[i] = v[j]; v[j] = t }
    return m % 2 ? v[(m + 1) / 2] : (v[m / 2] + v[m / 2 + 1]) / 2
}
END {
    printf "lever: %s (transom, 2 threads, %d interleaved runs each)\n", title, n[b]
    printf "  %-30s %.3g particle-steps/s, %.2f ns/pair/core (medians)\n", a ":", med(pss, a, n[a]), med(ns, a, n[a])
    printf "  %-30s %.3g particle-steps/s, %.2f ns/pair/core (medians)\n", b ":", med(pss, b, n[b]), med(ns, b, n[b])
    printf "  speed-up of the step: %.2f\n", med(pss, b, n[b]) / med(pss, a, n[a])
}' "$1"
}
ab "$out/levers.csv" --pair-loop gather symmetric
ab_summary "$out/levers.csv" transom_fn2.5/gather transom_fn2.5 \
    "each pair once and one neighbour list per step" | tee "$out/levers.txt"
ab "$out/levers_integrator.csv" --integrator predictor-corrector verlet --pair-precision single
ab_summary "$out/levers_integrator.csv" transom_fn2.5/single transom_fn2.5/single/verlet \
    "one rates pass a step, Verlet against the predictor-corrector (float pairs)" | tee -a "$out/levers.txt"

# The table: one line per case and size, the 2-thread figures with the speed-up over 1 thread.
awk -F, '
NR == 1 { for (i = 1; i <= NF; ++i) col[$i] = i; next }
{
    key = $col["case"] " " $col["particles"]
    if (!(key in seen)) { seen[key] = 1; order[++n] = key }
    t = $col["threads"]
    pss[key, t] = $col["particle_steps_per_s"]
    ns[key, t] = $col["ns_per_pair_core"]
    nb[key] = $col["mean_neighbours"]
    grid[key, t] = $col["grid_pct"]; rates[key, t] = $col["rates_pct"]; wallp[key, t] = $col["wall_pressure_pct"]
    filt[key, t] = $col["filter_pct"]; integ[key, t] = $col["integration_pct"]; shift[key, t] = $col["shifting_pct"]
    outp[key, t] = $col["output_pct_at_interval"]; mem[key, t] = $col["bytes_per_particle"]
}
END {
    printf "%-31s %8s %12s %12s %9s %9s %7s %7s %7s %7s %7s %7s %7s %8s\n", "case particles", "nbrs", \
        "p-steps/s 1T", "p-steps/s 2T", "speed-up", "ns/pair", "grid%", "wallp%", "rates%", "filt%", \
        "integ%", "shift%", "output%", "B/part"
    for (k = 1; k <= n; ++k) {
        key = order[k]
        s = pss[key, 1] > 0 ? pss[key, 2] / pss[key, 1] : 0
        printf "%-31s %8.1f %12.3g %12.3g %9.2f %9.2f %7.1f %7.1f %7.1f %7.1f %7.1f %7.1f %7.2f %8.0f\n", key, \
            nb[key], pss[key, 1], pss[key, 2], s, ns[key, 2], grid[key, 2], wallp[key, 2], rates[key, 2], \
            filt[key, 2], integ[key, 2], shift[key, 2], outp[key, 2], mem[key, 2]
    }
    print "(ns/pair: fused rates pass, per neighbour pair per core, 2 threads; percentages of a step at 2 threads;"
    print " output%: one frame at the case'"'"'s default interval; B/part: peak RSS growth per particle)"
}' "$csv" | tee "$out/benchmark_table.txt"
echo "benchmark: $csv" >&2
