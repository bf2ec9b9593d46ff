#!/usr/bin/env bash
# The GPU path, proved in one command (about 5 minutes on a fresh GPU machine): builds the
# release program, renders the paper's 24-movie set twice, once through an EGL device (a
# GPU's driver: FACESTUDY_EGL_PLATFORM=device) and once with Mesa's llvmpipe forced
# (surfaceless, LIBGL_ALWAYS_SOFTWARE=1), times both, compares every frame of every
# movie (bench/movie_compare: PSNR and the largest difference of one channel), and
# prints one table. Says plainly when the "device" was llvmpipe itself (no GPU here).
#
# usage: scripts/gpu_check.sh [OUT=results/gpu_check]
#   BUILD=build/ci scripts/gpu_check.sh   (an existing build folder instead of build/release)
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-results/gpu_check}
jobs=$(nproc)
t0=$SECONDS
if ! command -v cmake >/dev/null || ! command -v g++ >/dev/null; then
  ./scripts/setup-debian.sh  # needs Debian's package archive
fi
build=${BUILD:-build/release}
[ "$build" != build/release ] || cmake --preset release >/dev/null
cmake --build "$build" -j "$jobs" --target facestudy movie_compare >/dev/null
build_s=$((SECONDS - t0))
fs=$build/facestudy
rm -rf "$out"
mkdir -p "$out"
"$fs" actors --out "$out/actors" --quiet
workers=$((jobs < 4 ? jobs : 4))
render() {  # render NAME ENV...: the set into $out/NAME; prints its seconds
  local name=$1; shift
  local s=$SECONDS
  env "$@" "$fs" stimuli --actors "$out/actors" --out "$out/$name" --render-threads "$workers" \
    --quiet >"$out/$name.log" 2>&1 || { echo "FAILED: the $name set: $(tail -1 "$out/$name.log")" >&2; return 1; }
  echo $((SECONDS - s))
}
driver() { python3 -c 'import json,sys; print(json.load(open(sys.argv[1]))["renderer"])' "$1/manifest.json"; }
status=0
gpu_s=$(render device FACESTUDY_EGL_PLATFORM=device) || status=1
cpu_s=$(render llvmpipe FACESTUDY_EGL_PLATFORM=surfaceless LIBGL_ALWAYS_SOFTWARE=1 GALLIUM_DRIVER=llvmpipe) || status=1
[ $status -eq 0 ] || exit 1
gpu_driver=$(driver "$out/device")
cpu_driver=$(driver "$out/llvmpipe")
"$build/bench/movie_compare" "$out/llvmpipe" "$out/device" >"$out/compare.txt" || status=1
all=$(tail -1 "$out/compare.txt")
echo
echo "| set | renderer | seconds (24 movies, $workers workers) |"
echo "|---|---|---|"
echo "| EGL device | $gpu_driver | $gpu_s |"
echo "| llvmpipe | $cpu_driver | $cpu_s |"
echo
echo "frames compared: $(echo "$all" | awk '{print $2}'); min PSNR $(echo "$all" | awk '{print $3}') dB," \
  "mean PSNR $(echo "$all" | awk '{print $4}') dB, largest difference $(echo "$all" | awk '{print $5}') of 255" \
  "(per movie: $out/compare.txt); build ${build_s} s, all $((SECONDS - t0)) s on $jobs cores"
case "$gpu_driver" in
  *llvmpipe* | *softpipe* | *"Software Rasterizer"*)
    echo "NOT A GPU: the EGL device here is Mesa's software rasterizer; this run checks the script and the device path, not a GPU" ;;
esac
exit $status
