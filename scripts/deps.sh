#!/usr/bin/env bash
# Installs the Debian packages pushbelt builds and runs with, only those missing.
# Idempotent: a machine that has them all is left untouched (no apt-get update).
set -euo pipefail

packages=(
  build-essential cmake pkg-config
  libeigen3-dev libbullet-dev libassimp-dev libosmesa6-dev
  libyaml-cpp-dev libcli11-dev libpng-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  libopenmpi-dev openmpi-bin libhdf5-dev
  python3 python3-dev python3-matplotlib python3-numpy python3-h5py pybind11-dev
  ffmpeg
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed'; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "deps: all ${#packages[@]} Debian packages present"
  exit 0
fi

echo "deps: installing ${missing[*]}"
sudo_cmd=()
if [ "$(id -u)" -ne 0 ]; then
  command -v sudo >/dev/null || { echo "deps: need root (or sudo) to install: ${missing[*]}" >&2; exit 1; }
  sudo_cmd=(sudo)
fi
export DEBIAN_FRONTEND=noninteractive
"${sudo_cmd[@]}" apt-get update -qq
"${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
