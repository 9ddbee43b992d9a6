#!/usr/bin/env bash
# README command 1: install what is missing, build, and run the main job on two threads: the transom
# stern at Fn_T = 2.5 at its default resolution, then plot its wake. Extra arguments go to sph_omp.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install_deps.sh
bash scripts/build.sh
mkdir -p runs
cd runs
OMP_NUM_THREADS=2 ../build/sph_omp --case transom_fn2.5 "$@"
bash ../scripts/plot_transom.sh transom_fn2.5
