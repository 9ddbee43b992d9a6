#!/usr/bin/env bash
# Scripted ParaView check: a short transom run, its .pvd opened by pvbatch, the last frame rendered to
# a PNG with a fixed camera on the stern. Skipped (exit 77) when pvbatch, xvfb-run or the ParaView
# Python modules are not installed (bash scripts/install_paraview.sh installs them).
set -u
exe=$1
src=$(cd "$(dirname "$0")/.." && pwd)
modules="$src/build/paraview-python/usr/lib/python3/dist-packages"
if ! command -v pvbatch >/dev/null || ! command -v xvfb-run >/dev/null || [ ! -d "$modules/paraview" ]; then
    echo "render_check: skipped: pvbatch, xvfb-run or the ParaView Python modules missing (scripts/install_paraview.sh)"
    exit 77
fi
out=${RENDER_OUT:-$(mktemp -d)}
mkdir -p "$out"
# Fn_T = 2.5, T = 1 m, 2 particles per draft, 4 s: the body has ramped up and left a ventilated stern.
"$exe" --case transom_fn2.5 --resolution 2 --end-time 4 --output-interval 1 --output "$out/run" > "$out/run.log" 2>&1 ||
    { echo "render_check: the transom run failed:"; tail -3 "$out/run.log"; exit 1; }
lambda0=$(awk 'BEGIN { print 2 * 3.14159265358979 * 2.5 * 2.5 }')
# TERM=dumb: VTK's logger (loguru) colours its lines whenever TERM names a colour terminal, even into a
# file, which left ESC[0m lines in the test's log.
render() {
    PYTHONPATH="$modules" TERM=dumb xvfb-run -a -s "-screen 0 1600x900x24" \
        pvbatch "$src/scripts/render_transom.py" "$out/run/transom_fn2.5.pvd" "$out/stern.png" 1 "$lambda0" 0.5 \
        > "$out/render.log" 2>&1
}
# On a loaded machine the X server xvfb-run starts is sometimes not reachable yet ("bad X server
# connection"; seen in suite runs beside long runs, twice in a row on 2026-12-20 with four processes on
# the two cores): that failure, of the harness and not of the output, gets up to three more tries, 5, 15
# and 30 s apart; any other failure fails the test.
for pause in 5 15 30 ""; do
    render && break
    grep -q "bad X server connection" "$out/render.log" || { echo "render_check: pvbatch failed:"; tail -5 "$out/render.log"; exit 1; }
    [ -n "$pause" ] || { echo "render_check: X server not reachable in 4 tries:"; tail -5 "$out/render.log"; exit 1; }
    echo "render_check: X server not reachable, trying again in $pause s"
    sleep "$pause"
done
grep "render_transom:" "$out/render.log"
if grep -q $'\e' "$out/render.log"; then echo "render_check: ANSI escapes in pvbatch's log"; exit 1; fi
[ -f "$out/stern.png" ] || { echo "render_check: no PNG written"; exit 1; }
size=$(stat -c %s "$out/stern.png")
# A blank 1600x700 frame compresses to a few kB; the particles make it far larger.
[ "$size" -gt 20000 ] || { echo "render_check: PNG only $size bytes: nothing rendered?"; exit 1; }
echo "render_check: ok, $out/stern.png ($size bytes)"
