#!/usr/bin/env bash
# README command 2: install what is missing, build, and run the whole CTest suite on two cores.
# Extra arguments go to ctest (e.g. -L unit, -LE validation).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install_deps.sh
bash scripts/build.sh
cd build
ctest -j2 --output-on-failure "$@"
