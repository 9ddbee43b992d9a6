#!/usr/bin/env bash
# Optional: installs headless ParaView for the render check (about 700 MB; not part of the required
# install). pvbatch comes from Debian's `paraview`; its Python modules (python3-paraview) conflict with
# python3-vtk9, so the package is unpacked into build/paraview-python instead of installed
# (../shared/PARAVIEW.md). Rendering needs an X server: xvfb-run.
set -euo pipefail
cd "$(dirname "$0")/.."
sudo=""
[ "$(id -u)" -eq 0 ] || sudo="sudo"
need=()
command -v pvbatch >/dev/null || need+=(paraview)
command -v xvfb-run >/dev/null || need+=(xvfb xauth)
if [ ${#need[@]} -gt 0 ]; then
    $sudo apt-get update -q
    DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -q --no-install-recommends "${need[@]}"
fi
target=build/paraview-python
if [ ! -d "$target/usr/lib/python3/dist-packages/paraview" ]; then
    mkdir -p "$target"
    (cd "$target" && apt-get download python3-paraview && dpkg-deb -x python3-paraview_*.deb . && rm -f python3-paraview_*.deb)
fi
echo "install_paraview: pvbatch $(command -v pvbatch), modules in $target"
