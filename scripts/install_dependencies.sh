#!/usr/bin/env bash
# Installs the Debian packages lbdem needs, only those that are missing.
# Debian bookworm, run as root (or with sudo available).
set -euo pipefail

packages=(
  g++ cmake ninja-build make
  liggghts libliggghts-dev
  lammps liblammps-dev        # the second engine (lbdem_lammps)
  libopenmpi-dev openmpi-bin
  libeigen3-dev libhdf5-openmpi-dev
  python3 python3-numpy python3-matplotlib python3-scipy python3-h5py
  python3-paraview  # VTK's XDMF readers, for the io_xdmf_reader test
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "lbdem: all Debian packages present."
  exit 0
fi

echo "lbdem: installing ${missing[*]}"
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
