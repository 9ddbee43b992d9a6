#!/usr/bin/env bash
# Bad input gets one clear line on stderr and a non-zero exit, and writes nothing; a run owns its output
# folder (a second run into it is refused), and a full disk is named and leaves whole files.
set -u
exe=$1
tmp=$(mktemp -d)
trap 'umount "$tmp/small" 2>/dev/null; rm -rf "$tmp"' EXIT
fail=0

expect_error() {  # expect_error "pattern" args...
    local pattern=$1; shift
    local err rc
    err=$(cd "$tmp" && "$exe" "$@" 2>&1 >/dev/null); rc=$?
    if [ "$rc" -eq 0 ]; then echo "FAIL: '$*' exited 0"; fail=1; return; fi
    if [ "$(printf '%s\n' "$err" | wc -l)" -ne 1 ]; then echo "FAIL: '$*' printed more than one line: $err"; fail=1; fi
    if ! printf '%s' "$err" | grep -q -- "$pattern"; then echo "FAIL: '$*' said '$err', expected '$pattern'"; fail=1; fi
    echo "ok: $* -> $err"
}

expect_error "not in" --case no_such_case
expect_error "resolution" --case dam_break --resolution -4
expect_error "resolution" --case dam_break --resolution abc
expect_error "cfl" --case dam_break --cfl 0
expect_error "integrator" --case dam_break --integrator leapfrog
expect_error "c0" --case dam_break --c0 5 --c0-factor 10
expect_error "--boundary: must be one of combined, dynamic, extrapolated, got .mirrored." --case dam_break --boundary mirrored
expect_error "boundary-viscosity" --case dam_break --boundary-viscosity -1
expect_error "wall-repulsion" --case dam_break --wall-repulsion -1
expect_error "shifting" --case dam_break --shifting -0.1
expect_error "--shifting-max-pressure must be in" --case dam_break --shifting-max-pressure 1e13
expect_error "--density-diffusion must be in \\[0, 1\\], got 2" --case dam_break --density-diffusion 2
expect_error "--cavitation-pressure must be in \\[-1e+09, 0\\] Pa, got 5" --case dam_break --cavitation-pressure 5
expect_error "--suction-top must be in \\[-1e+06, 1e+06\\] m, got 1e+07" --case dam_break --suction-top 1e7
expect_error "--suction-top applies to walls that hold suction" --case dam_break --suction-top 0.25
expect_error "--suction-top applies to walls that hold suction" --case transom --boundary-floor on --suction-top 0
expect_error "--boundary-floor: must be one of off, on, got .maybe." --case dam_break --boundary-floor maybe
expect_error "--viscosity: must be one of artificial, none, got .laminar." --case dam_break --viscosity laminar
expect_error "--shifting-surface: must be one of dropped, tangential, got .normal." --case dam_break --shifting-surface normal
expect_error "--scheme: must be one of case, paper, got .delta." --case dam_break --scheme delta
expect_error "--xsph-walls: must be one of off, on, got .yes." --case dam_break --xsph-walls yes
expect_error "--tension-control: must be one of off, on, got .1." --case dam_break --tension-control 1
expect_error "tensile instability control is built for the artificial viscosity" --case dam_break --tension-control on --viscosity none
expect_error "--develop must be in" --case transom --develop 0.1
expect_error "--depth must be in" --case transom --depth 0.05
expect_error "--start-gap must be in" --case transom --tank towed --start-gap 0
expect_error "--start-gap applies to the towed tank" --case transom --tank channel --start-gap 1
expect_error "takes no --start-gap" --case dam_break --start-gap 1
expect_error "--ahead-gap must be in" --case transom --tank towed --ahead-gap -1
expect_error "--ahead-gap applies to the towed tank" --case transom --tank channel --ahead-gap 1
expect_error "takes no --ahead-gap" --case dam_break --ahead-gap 1
expect_error "--hold-stream applies to the open channel" --case transom --tank towed --hold-stream on
expect_error "--hold-stream: must be one of off, on, got .yes." --case transom --hold-stream yes
expect_error "takes no --hold-stream" --case dam_break --hold-stream on
expect_error "--floor applies to the open channel" --case transom --tank towed --floor slides
expect_error "--floor: must be one of grips, slides, got .smooth." --case transom --floor smooth
expect_error "takes no --floor" --case dam_break --floor grips
expect_error "--hull: must be one of grips, slides, got .smooth." --case transom --hull smooth
expect_error "takes no --hull" --case dam_break --hull slides
expect_error "--tank: must be one of channel, towed, got .open." --case transom --tank open
expect_error "takes no --tank" --case dam_break --tank channel
expect_error "--bow: must be one of ramp, stem, got .round." --case transom --bow round
expect_error "takes no --bow" --case dam_break --bow ramp
expect_error "no case" --end-time 1
expect_error "not writable\|cannot create" --case dam_break --output /proc/sph_omp_out
printf 'case = "dam_break"\nresolutoin = 3\n' > "$tmp/bad.toml"
expect_error "unknown option 'resolutoin' in $tmp/bad.toml (did you mean 'resolution'?)" --config "$tmp/bad.toml"
printf 'case = "dam_break"\nresolution = [[[\n' > "$tmp/broken.toml"
expect_error "." --config "$tmp/broken.toml"
expect_error "." --config "$tmp/missing.toml"
left=$(find "$tmp" -mindepth 1 -not -name '*.toml' | head -1)  # before the good runs below
if [ -n "$left" ]; then echo "FAIL: bad input wrote $left"; fail=1; fi
# A run's config.toml reproduces it.
if (cd "$tmp" && "$exe" --case dam_break --resolution 6 --end-time 0.002 --output run1 >/dev/null &&
    "$exe" --config run1/config.toml --output run2 >/dev/null); then
    cmp -s <(grep -v '^# particles' "$tmp/run1/config.toml") <(grep -v '^# particles' "$tmp/run2/config.toml") ||
        { echo "FAIL: config.toml of the rerun differs"; fail=1; }
    echo "ok: --config run1/config.toml reruns the same configuration"
else
    echo "FAIL: rerun from config.toml failed"; fail=1
fi
# The transom's own options are part of its config.toml too.
if (cd "$tmp" && "$exe" --case transom --froude 3 --draft 0.5 --resolution 2 --end-time 0.001 \
        --boundary dynamic --boundary-viscosity 0.5 --boundary-floor on --wall-repulsion 2 --ramp 7.5 --window 1.5 \
        --tank channel --hold-stream off --floor grips --hull slides --bow stem --output tr1 >/dev/null &&
    "$exe" --config tr1/config.toml --output tr2 >/dev/null) &&
    grep -q "^froude = 3$" "$tmp/tr2/config.toml" && grep -q "^draft = 0.5$" "$tmp/tr2/config.toml" &&
    grep -q '^boundary = "dynamic"$' "$tmp/tr2/config.toml" && grep -q "^wall-repulsion = 2$" "$tmp/tr2/config.toml" &&
    grep -q "^boundary-viscosity = 0.5$" "$tmp/tr2/config.toml" &&
    grep -q '^boundary-floor = "on"$' "$tmp/tr2/config.toml" && grep -q "^ramp = 7.5$" "$tmp/tr2/config.toml" &&
    grep -q "^window = 1.5$" "$tmp/tr2/config.toml" && grep -q '^tank = "channel"$' "$tmp/tr2/config.toml" &&
    grep -q "^develop = 4$" "$tmp/tr2/config.toml" && grep -q '^bow = "stem"$' "$tmp/tr2/config.toml" &&
    grep -q '^hold-stream = "off"$' "$tmp/tr2/config.toml" && grep -q '^floor = "grips"$' "$tmp/tr2/config.toml" &&
    grep -q '^hull = "slides"$' "$tmp/tr2/config.toml" &&
    grep -q "body 10 T long, stem bow" "$tmp/tr2/config.toml"; then
    echo "ok: transom --froude/--draft/--boundary/--boundary-viscosity/--boundary-floor/--wall-repulsion/--ramp/--window/--tank/--hold-stream/--floor/--hull/--bow rerun from config.toml"
else
    echo "FAIL: transom config.toml lost --froude, --draft, --boundary, --boundary-viscosity, --boundary-floor, --wall-repulsion, --ramp, --window, --tank, --hold-stream, --floor, --hull or --bow"; fail=1
fi
# The towed tank's start and ahead gaps are part of its config.toml.
if (cd "$tmp" && "$exe" --case transom --froude 1 --resolution 2 --end-time 0.001 --tank towed --start-gap 2 --ahead-gap 3 --output tr5 >/dev/null &&
    "$exe" --config tr5/config.toml --output tr6 >/dev/null) && grep -q "^start-gap = 2$" "$tmp/tr6/config.toml" &&
    grep -q "^ahead-gap = 3$" "$tmp/tr6/config.toml"; then
    echo "ok: transom --start-gap/--ahead-gap rerun from config.toml"
else
    echo "FAIL: transom --start-gap or --ahead-gap lost in config.toml"; fail=1
fi
# The cavitation pressure is part of config.toml (and left out when there is none).
if (cd "$tmp" && "$exe" --case dam_break --resolution 10 --end-time 0.001 --cavitation-pressure -98985 --output cav1 >/dev/null &&
    "$exe" --config cav1/config.toml --output cav2 >/dev/null) && grep -q "^cavitation-pressure = -98985$" "$tmp/cav2/config.toml" &&
    grep -q "^tension-control" "$tmp/run1/config.toml" && ! grep -q "cavitation" "$tmp/run1/config.toml"; then
    echo "ok: --cavitation-pressure rerun from config.toml"
else
    echo "FAIL: --cavitation-pressure lost in config.toml (or written without it)"; fail=1
fi
# The height up to which walls hold suction is part of config.toml (left out when it is every height).
if (cd "$tmp" && "$exe" --case dam_break --resolution 10 --end-time 0.001 --boundary extrapolated --boundary-floor off --suction-top 0.25 --output top1 >/dev/null &&
    "$exe" --config top1/config.toml --output top2 >/dev/null) && grep -q "^suction-top = 0.25$" "$tmp/top2/config.toml" &&
    ! grep -q "suction-top" "$tmp/run1/config.toml"; then
    echo "ok: --suction-top rerun from config.toml"
else
    echo "FAIL: --suction-top lost in config.toml (or written without it)"; fail=1
fi
# The transom's wall repulsion switched off (its default is g T) stays off, and shifting switched on
# (default off) stays on, when rerun from config.toml.
if (cd "$tmp" && "$exe" --case transom_fn2 --resolution 2 --end-time 0.001 --wall-repulsion 0 --shifting 0.08 \
        --output tr3 >/dev/null &&
    "$exe" --config tr3/config.toml --output tr4 >/dev/null) && grep -q "^wall-repulsion = 0$" "$tmp/tr4/config.toml" &&
    grep -q "^shifting = 0.08$" "$tmp/tr4/config.toml" && grep -q "^cfl = 0.2$" "$tmp/tr4/config.toml"; then
    echo "ok: transom --wall-repulsion 0 --shifting 0.08 rerun from config.toml (numbers in their shortest form)"
else
    echo "FAIL: transom --wall-repulsion 0 or --shifting 0.08 lost in config.toml"; fail=1
fi
expect_error "froude" --case transom_fn2 --froude 3
expect_error "ramp" --case dam_break --ramp 5
expect_error "ramp" --case transom_fn2 --ramp -1
expect_error "window" --case dam_break --window 2
expect_error "window" --case transom_fn2 --window 0.1
expect_error "density-band" --case dam_break --density-band 0
# A run far above the CFL limit is stopped by the health monitor: exit 1, one line with the cause.
err=$(cd "$tmp" && "$exe" --case dam_break --resolution 10 --cfl 3 --end-time 0.5 --output unstable 2>&1 >/dev/null); rc=$?
if [ "$rc" -ne 1 ] || [ "$(printf '%s\n' "$err" | wc -l)" -ne 1 ] || ! printf '%s' "$err" | grep -q "CFL too large"; then
    echo "FAIL: unstable run gave rc $rc and '$err'"; fail=1
else
    echo "ok: unstable run -> $err"
fi
# --resume: only with a run folder, and without options of its own.
expect_error "no .*config.toml" --resume "$tmp/no_such_run"
expect_error "do not give --alpha" --resume "$tmp/run1" --alpha 0.1
expect_error "no checkpoint" --resume "$tmp/run1"
# Ctrl-C (SIGINT) writes a checkpoint and stops with exit 130; --resume finishes the run, and its
# diagnostics are those of the same run made without the interruption.
# The signal goes once the run has written its second frame (t = 0.05 s of 1 s), not after a fixed
# sleep: on an idle machine the whole run can end within a second.
long=(--case dam_break --resolution 20 --end-time 1 --output-interval 0.05)
(cd "$tmp" && TERM=xterm-256color "$exe" "${long[@]}" --output through >"$tmp/through.log" 2>&1)
if grep -q $'\e' "$tmp/through.log"; then
    echo "FAIL: a run's log (not a terminal) holds an ANSI escape"; fail=1
else
    echo "ok: a run's log (not a terminal) holds no ANSI escape"
fi
(cd "$tmp" && exec "$exe" "${long[@]}" --output stopped >/dev/null 2>"$tmp/stopped.err") &
pid=$!
for _ in $(seq 600); do
    [ -f "$tmp/stopped/frames/frame_00001.vtu" ] && break
    sleep 0.1
done
kill -INT $pid
wait $pid; rc=$?
if [ "$rc" -ne 130 ] || ! grep -q "sph_omp --resume stopped" "$tmp/stopped.err" || [ ! -f "$tmp/stopped/checkpoint.bin" ]; then
    echo "FAIL: SIGINT gave rc $rc, '$(cat "$tmp/stopped.err")'"; fail=1
elif ! (cd "$tmp" && "$exe" --resume stopped >/dev/null); then
    echo "FAIL: --resume stopped failed"; fail=1
elif ! cmp -s "$tmp/through/diagnostics.csv" "$tmp/stopped/diagnostics.csv"; then
    echo "FAIL: the resumed run's diagnostics.csv differs from the uninterrupted run's"; fail=1
else
    echo "ok: SIGINT -> rc 130, $(cat "$tmp/stopped.err"); --resume reproduces the run"
fi
# Two runs into one folder: the second, and a --resume of the live run, are refused with one line
# naming the folder and the first run's process id; the first run's files come out whole.
(cd "$tmp" && exec "$exe" "${long[@]}" --output busy >/dev/null 2>&1) &
pid=$!
for _ in $(seq 100); do [ -f "$tmp/busy/config.toml" ] && break; sleep 0.1; done
expect_error "output folder 'busy' is in use by another run (process $pid)" "${long[@]}" --output busy
expect_error "output folder 'busy' is in use by another run (process $pid)" --resume busy
wait $pid; rc=$?
if [ "$rc" -ne 0 ] || ! cmp -s "$tmp/through/diagnostics.csv" "$tmp/busy/diagnostics.csv" ||
    ! cmp -s "$tmp/through/front.csv" "$tmp/busy/front.csv"; then
    echo "FAIL: the first run into a shared folder ended with rc $rc or its files differ from a lone run's"; fail=1
else
    echo "ok: the first run into a shared folder is whole"
fi
# A full disk (a 300 kB tmpfs, where mounting is allowed): exit 1, one line naming the cause and the
# file, no partial frame, the .pvd whole (every frame it lists exists).
small="$tmp/small"
mkdir -p "$small"
if mount -t tmpfs -o size=300k tmpfs "$small" 2>/dev/null; then
    err=$(cd "$tmp" && "$exe" "${long[@]}" --output small/run 2>&1 >/dev/null); rc=$?
    last=$(printf '%s\n' "$err" | tail -1)
    listed=$(grep -o 'file="[^"]*"' "$small/run/dam_break.pvd" | sed 's/file="//; s/"//')
    missing=0; for f in $listed; do [ -f "$small/run/$f" ] || missing=1; done
    frames=$(find "$small/run/frames" -name 'frame_*' | wc -l)
    if [ "$rc" -ne 1 ] || ! printf '%s' "$last" | grep -q "cannot write .*: No space left on device" ||
        printf '%s' "$last" | grep -q '\.tmp' || [ "$missing" -ne 0 ] ||
        [ "$frames" -ne "$(printf '%s\n' "$listed" | grep -c .)" ]; then
        echo "FAIL: full disk gave rc $rc, '$last', $frames frame files for $(printf '%s\n' "$listed" | grep -c .) listed"; fail=1
    else
        echo "ok: full disk -> $last ($frames whole frames, all listed)"
    fi
    umount "$small"
else
    echo "note: cannot mount a tmpfs here: the full-disk check is left to the unit test OutputSafety.*"
fi
"$exe" --help | grep -q -- "--resolution" || { echo "FAIL: --help lacks --resolution"; fail=1; }
"$exe" --list-cases | grep -q "dam_break" || { echo "FAIL: --list-cases lacks dam_break"; fail=1; }
exit $fail
