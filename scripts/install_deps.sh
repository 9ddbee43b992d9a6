#!/usr/bin/env bash
# Installs the Debian 12 packages sph_omp needs, only those missing (fast when all are present).
set -euo pipefail
packages=(g++ make cmake libeigen3-dev libvtk9-dev libcli11-dev libgtest-dev libbenchmark-dev gnuplot-nox python3)
missing=()
for p in "${packages[@]}"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
    echo "install_deps: installing ${missing[*]}"
    sudo=""
    [ "$(id -u)" -eq 0 ] || sudo="sudo"
    $sudo apt-get update -q
    DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -q --no-install-recommends "${missing[@]}"
fi
