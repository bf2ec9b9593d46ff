#!/usr/bin/env bash
# Installs what facestudy builds and tests with, if any of it is missing: the Debian 12
# packages (R and the R packages the statistics tests compare against among them) and the
# two validators from npm at pinned versions, bids-validator and Khronos's gltf-validator,
# into $FACESTUDY_TOOLS (default /usr/local/lib/facestudy-tools), where the tests look.
# Run as root (or with sudo available). Idempotent: does nothing when all are present.
# Costs on a fresh machine: docs/building.md.
set -euo pipefail

packages=(
  cmake g++ make pkg-config git
  libeigen3-dev libboost-math-dev
  libglfw3-dev libegl-dev libgl-dev libopengl-dev libegl-mesa0 libgl1-mesa-dri libgbm1
  libavcodec-dev libavformat-dev libswscale-dev libswresample-dev libavutil-dev libx264-dev ffmpeg
  portaudio19-dev
  libsqlite3-dev libcairo2-dev libcpp-httplib-dev libssl-dev
  libtomlplusplus-dev nlohmann-json3-dev libcli11-dev libstb-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  xvfb xdotool x11-utils fonts-dejavu-core python3 python3-numpy bc chromium nodejs
  clang libclang-rt-14-dev clang-format
  r-base-core r-cran-lme4 r-cran-bradleyterry2 r-cran-bayesfactor r-cran-ordinal
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
if [ ${#missing[@]} -eq 0 ]; then
  echo "setup: all ${#packages[@]} Debian packages present"
else
  echo "setup: installing ${#missing[@]} Debian packages: ${missing[*]}"
  $SUDO apt-get update -qq
  $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
  # Debian 12's nodejs comes without npm; an image may bring its own.
  if ! command -v npm >/dev/null; then $SUDO apt-get install -y -qq --no-install-recommends npm >/dev/null; fi
fi

# The validators, pinned. Each goes into a staging folder renamed when whole, so a killed
# install leaves no half a validator for the tests to find.
tools=${FACESTUDY_TOOLS:-/usr/local/lib/facestudy-tools}
npm_tool() {  # npm_tool NAME VERSION FILE-THAT-PROVES-IT
  local dir=$tools/$1-$2
  if [ -e "$dir/$3" ]; then echo "setup: $1 $2 present"; return; fi
  echo "setup: installing $1 $2 from npm into $dir"
  local staging=$dir.tmp-$$
  $SUDO mkdir -p "$tools" && $SUDO rm -rf "$staging"
  if ! $SUDO npm install --silent --no-audit --no-fund --prefix "$staging" "$1@$2" >/dev/null; then
    $SUDO rm -rf "$staging"
    echo "setup: npm could not install $1@$2" >&2
    exit 1
  fi
  $SUDO rm -rf "$dir" && $SUDO mv -T "$staging" "$dir"
}
npm_tool bids-validator 1.15.0 node_modules/.bin/bids-validator
npm_tool gltf-validator 2.0.0-dev.3.10 node_modules/gltf-validator/package.json
echo "setup: done"
