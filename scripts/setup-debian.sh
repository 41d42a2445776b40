#!/usr/bin/env bash
# Install the Debian 12 packages rotorsim builds, tests and plots with.
# Safe to run again: installs only what is missing.
set -euo pipefail
pkgs=(cmake g++ make libsimbody-dev libeigen3-dev libtinyxml2-dev libcli11-dev nlohmann-json3-dev
      libgtest-dev googletest libbenchmark-dev libfftw3-dev pkg-config python3-matplotlib
      openmpi-bin libopenmpi-dev)
missing=()
for p in "${pkgs[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  SUDO=""; [ "$(id -u)" -ne 0 ] && SUDO="sudo"
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq "${missing[@]}"
fi
