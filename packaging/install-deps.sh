#!/usr/bin/env bash
# Installs the Debian 12 packages Skytrace needs to build, test and run the demo.
# Only missing packages are installed; nothing is asked (DEBIAN_FRONTEND=noninteractive).
set -euo pipefail

packages=(
    build-essential cmake ninja-build pkg-config clang-format
    qt6-base-dev qt6-tools-dev qt6-tools-dev-tools qt6-l10n-tools qt6-svg-dev
    libqcustomplot-dev libeigen3-dev libgdal-dev gdal-bin libnlopt-dev libbenchmark-dev libdeflate-dev
    fonts-dejavu-core xvfb xauth
    poppler-utils texlive-latex-base texlive-latex-recommended texlive-publishers
    appstream desktop-file-utils
)

missing=()
for p in "${packages[@]}"; do
    if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed'; then
        missing+=("$p")
    fi
done

if [ ${#missing[@]} -eq 0 ]; then
    echo "install-deps: all ${#packages[@]} packages present"
    exit 0
fi

echo "install-deps: installing ${missing[*]}"
SUDO=""
if [ "$(id -u)" -ne 0 ]; then
    SUDO="sudo"
fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
