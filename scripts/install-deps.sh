#!/usr/bin/env bash
# Installs every Debian 12 package PairLab needs. Non-interactive and safe to re-run:
# packages already present are skipped, so a second run costs a dpkg query, not a download.
set -euo pipefail

packages=(
  build-essential cmake ninja-build pkg-config git clang-format ccache
  libeigen3-dev libsqlite3-dev libsqlitecpp-dev sqlite3
  libpq-dev postgresql libssl-dev
  slurm-wlm munge
  libcli11-dev nlohmann-json3-dev
  libgtest-dev libbenchmark-dev
  libopenni2-dev libopenni2-0 openni2-utils libusb-1.0-0-dev
  libfreenect-dev libfreenect0.5 libfreenect-bin
  libopencv-dev
  libtinyxml2-dev
  libhdf5-dev python3-h5py
  libzmq3-dev cppzmq-dev python3-zmq
  qt6-base-dev qt6-charts-dev libqt6charts6 libqt6opengl6-dev libgl-dev libxkbcommon-dev
  xvfb xauth openbox qt6-qpa-plugins
  clang libclang-rt-14-dev
  python3-dev python3-numpy pybind11-dev
  debhelper dh-python help2man lintian debootstrap
)
# The PyTorch reference (bench/reference and tools/) is optional: only tests/python needs Python,
# and only the system's python3 with NumPy (the module python3-pairlab is built against).
if [[ "${PAIRLAB_WITH_TORCH:-0}" == "1" ]]; then
  packages+=(python3-torch libopenblas0-pthread)
fi
# Blender is only for the independent BVH check (tools/blender_check.py), never for tests.
if [[ "${PAIRLAB_WITH_BLENDER:-0}" == "1" ]]; then
  packages+=(blender)
fi

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if ((${#missing[@]} == 0)); then
  echo "install-deps: all ${#packages[@]} packages present"
  exit 0
fi

echo "install-deps: installing ${missing[*]}"
SUDO=""
if [[ $(id -u) -ne 0 ]]; then SUDO="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
