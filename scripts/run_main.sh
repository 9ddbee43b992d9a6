#!/usr/bin/env bash
# README command 1: install what is missing, build, and run the main job on two threads.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install_deps.sh
bash scripts/build.sh
mkdir -p runs
cd runs
OMP_NUM_THREADS=2 ../build/sph_omp --case dam_break "$@"
