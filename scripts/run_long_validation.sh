#!/usr/bin/env bash
# The long validation runs (label validation_long): the transom at Fn_T = 2 and 2.5 against the
# physical bounds of VALIDATION.md section 3, Fn_T = 3, the regime's order, and the wet transom at
# T/dx = 6 (towed), and the regime's order in the held channel at T/dx = 6: about 70 minutes on 2
# cores (session 42; the held channel's Fn_T 2.5 run, 199,000 particles at T/dx 6, takes 38 of them).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install_deps.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DSPH_LONG_VALIDATION=ON > build.log 2>&1 || { cat build.log; exit 1; }
cmake --build build -j"$(nproc)" >> build.log 2>&1 || { tail -50 build.log; exit 1; }
cd build
ctest -L validation_long --output-on-failure -V "$@"
