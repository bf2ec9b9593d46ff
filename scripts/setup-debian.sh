#!/usr/bin/env bash
# Installs the Debian 12 packages facestudy builds and tests with, if any is missing.
# Run as root (or with sudo available). Idempotent: does nothing when all are present.
set -euo pipefail

packages=(
  cmake g++ make pkg-config git
  libeigen3-dev libboost-math-dev
  libglfw3-dev libegl-dev libgl-dev libopengl-dev libegl-mesa0 libgl1-mesa-dri libgbm1
  libavcodec-dev libavformat-dev libswscale-dev libavutil-dev libx264-dev ffmpeg
  libsqlite3-dev libcairo2-dev libcpp-httplib-dev libssl-dev
  libtomlplusplus-dev nlohmann-json3-dev libcli11-dev libstb-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  xvfb xdotool x11-utils fonts-dejavu-core python3 bc chromium nodejs
  clang libclang-rt-14-dev clang-format
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "setup: all ${#packages[@]} Debian packages present"
  exit 0
fi

echo "setup: installing ${#missing[@]} Debian packages: ${missing[*]}"
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
echo "setup: done"
