#!/usr/bin/env bash
# Benchmark of the stimulus set (the stimulus issue's figures): builds the whole 24-movie
# set from the built-in actors, prints the wall time and the per-stage times (solve, mesh,
# render, encode), then, movie by movie, encodes its decoded 480x640 frames with ffmpeg's own
# libx264 (same preset, CRF and thread count, RGB input converted to yuv420p by ffmpeg) and
# with our encode stage alone (build/release/bench/encode_bench, H264Mp4Writer), and prints
# the ratio of ours to ffmpeg's. With COMPARE_LIGHTING=1 it also builds the set
# with --per-pixel-lighting and prints its wall time and the PSNR of its movies against
# the default (per vertex) ones, per movie (ffmpeg's psnr filter, average over frames).
#   [COMPARE_LIGHTING=1] bench/stimuli_bench.sh [build/release]
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build/release}
fs="$build/facestudy"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
"$fs" actors --out "$tmp/actors" --quiet >/dev/null
start=$(date +%s.%N)
"$fs" stimuli --actors "$tmp/actors" --out "$tmp/set" --quiet | tee "$tmp/summary.txt"
end=$(date +%s.%N)
in_set=$(grep -o 'encode [0-9.]* s' "$tmp/summary.txt" | awk '{print $2}')
frames=0
ref=0
ours=0
for m in "$tmp"/set/*.mp4; do
  ffmpeg -v error -i "$m" -f rawvideo -pix_fmt rgb24 "$tmp/raw.rgb"
  n=$(( $(stat -c %s "$tmp/raw.rgb") / (480 * 640 * 3) ))
  frames=$((frames + n))
  t0=$(date +%s.%N)
  ffmpeg -v error -y -f rawvideo -pix_fmt rgb24 -s 480x640 -r 30 -i "$tmp/raw.rgb" -c:v libx264 -preset veryfast \
    -crf 16 -g 30 -threads 1 -pix_fmt yuv420p -movflags +faststart "$tmp/ref.mp4"
  t1=$(date +%s.%N)
  ref=$(echo "$ref + $t1 - $t0" | bc -l)
  t=$("$build/bench/encode_bench" "$tmp/raw.rgb" "$tmp/ours.mp4" | awk '{print $3}')
  ours=$(echo "$ours + $t" | bc -l)
  rm -f "$tmp/raw.rgb"
done
printf 'whole set: %.1f s wall (24 movies)\n' "$(echo "$end - $start" | bc -l)"
printf 'encode stage alone: ours %.2f s, ffmpeg libx264 %.2f s for the same %d frames, ratio %.2f\n' \
  "$ours" "$ref" "$frames" "$(echo "$ours / $ref" | bc -l)"
printf 'encode stage in the set: %.2f s (on its own thread, sharing the cores with the renderer)\n' "$in_set"
if [ "${COMPARE_LIGHTING:-0}" = 1 ]; then
  start=$(date +%s.%N)
  "$fs" stimuli --actors "$tmp/actors" --out "$tmp/per_pixel" --quiet --per-pixel-lighting >/dev/null
  end=$(date +%s.%N)
  printf 'per-pixel lighting: whole set %.1f s wall\n' "$(echo "$end - $start" | bc -l)"
  for m in "$tmp"/set/*.mp4; do
    ffmpeg -i "$m" -i "$tmp/per_pixel/$(basename "$m")" -lavfi psnr -f null - 2>&1 |
      grep -o 'average:[0-9.inf]*' | sed "s|average:|$(basename "$m" .mp4): PSNR per vertex vs per pixel |; s|$| dB|"
  done | sort -t" " -k8 -n | sed -n '1p;$p' | sed '1s/^/lowest  /; 2s/^/highest /'
fi
