#!/usr/bin/env bash
# The benchmark's quick mode runs and writes one CSV row per configuration (dam break, transom, transom
# with the dynamic boundary) and thread count, every figure a finite positive number (the shares may
# be 0, but the transom's own walls, extrapolated from the fluid, spend time in their wall pass). Not
# a timing test: no figure is compared to a target.
set -euo pipefail
exe="$1"
out="$2"
rm -rf "$out"
bash "$(dirname "$0")/../scripts/benchmark.sh" --quick --exe "$exe" "$out" > "$out.log" 2>&1 || { cat "$out.log"; exit 1; }
csv="$out/benchmark.csv"
awk -F, '
NR == 1 { cols = NF; for (i = 1; i <= NF; ++i) { name[i] = $i; if ($i == "wall_pressure_pct") col_wallp = i }; next }
{
    rows++
    if (NF != cols) { print "row " NR ": " NF " fields, header has " cols; bad = 1 }
    for (i = 2; i <= NF; ++i) {
        share = name[i] ~ /_pct/
        if ($i !~ /^[0-9.eE+-]+$/ || (!share && $i + 0 <= 0) || $i + 0 < 0) {
            print "row " NR ", " name[i] " = " $i; bad = 1
        }
    }
    seen[$1 " " $4] = 1
    if ($1 == "transom_fn2.5" && $col_wallp + 0 <= 0) { print "row " NR ": the transom spent no time in its wall pass"; bad = 1 }
}
END {
    if (rows != 6) { print rows " rows, expected 6 (3 configurations x 2 thread counts)"; bad = 1 }
    split("dam_break transom_fn2.5 transom_fn2.5/dynamic/floor-on/D=0", configs, " ")
    for (c in configs) for (t = 1; t <= 2; ++t)
        if (!((configs[c] " " t) in seen)) { print "missing " configs[c] " at " t " thread(s)"; bad = 1 }
    exit bad
}' "$csv"
grep -q "speed-up" "$out/benchmark_table.txt" || { echo "no table"; exit 1; }
# The levers' A/Bs: one gather and one symmetric row, one predictor-corrector and one Verlet row, and
# their ratios.
[ "$(grep -c '^transom_fn2.5/gather,' "$out/levers.csv")" -eq 1 ] &&
    [ "$(grep -c '^transom_fn2.5,' "$out/levers.csv")" -eq 1 ] || { echo "levers.csv lacks its A/B rows"; exit 1; }
[ "$(grep -c '^transom_fn2.5/single,' "$out/levers_integrator.csv")" -eq 1 ] &&
    [ "$(grep -c '^transom_fn2.5/single/verlet,' "$out/levers_integrator.csv")" -eq 1 ] ||
    { echo "levers_integrator.csv lacks its A/B rows"; exit 1; }
[ "$(grep -c "speed-up of the step: [0-9]" "$out/levers.txt")" -eq 2 ] || { echo "no lever ratios"; exit 1; }
echo "benchmark quick mode: ok ($csv)"
