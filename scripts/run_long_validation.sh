#!/usr/bin/env bash
# The long validation runs (label validation_long): the transom at Fn_T = 2 and 2.5 against the
# physical bounds of VALIDATION.md section 3, Fn_T = 3, the regime's order, and the wet transom at
# T/dx = 6 (towed), and the regime's order in the held channel at T/dx = 6: about 36 minutes on 2
# cores (session 33), a minute or two more with session 34's window of 4 lambda0 at Fn_T 2.5.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install_deps.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DSPH_LONG_VALIDATION=ON > build.log 2>&1 || { cat build.log; exit 1; }
cmake --build build -j"$(nproc)" >> build.log 2>&1 || { tail -50 build.log; exit 1; }
cd build
ctest -L validation_long --output-on-failure -V "$@"
