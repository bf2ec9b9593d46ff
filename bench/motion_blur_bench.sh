#!/usr/bin/env bash
# The motion blur drawn as a frame's motion needs (stimuli/stimulus_set/mesh_movie.h)
# against every sub-frame drawn (--every-subframe), in one run: the whole 24-movie set of
# the built-in actors is built both ways alternately, ROUNDS times each, then ffmpeg's own
# libx264 encodes the frames of the set (decoded, the set's preset, CRF and GOP, one
# thread a movie) to give the issue's reference. Prints each round, the medians, the
# ratios (default / every sub-frame; default / ffmpeg's encode, the issue's target: at most
# 4), and how far the movies are apart: ffmpeg's PSNR (YUV) and SSIM of each movie against
# its every-sub-frame twin, beside the same measures of that twin against itself encoded
# once more at the set's settings (what one more generation of H.264 changes).
#   bench/motion_blur_bench.sh [ROUNDS=2] [BUILD=build/release]
set -euo pipefail
cd "$(dirname "$0")/.."
rounds=${1:-2}
fs=${2:-build/release}/facestudy
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
"$fs" actors --out "$tmp/actors" --quiet >/dev/null
declare -A times=([every]="" [default]="")
for r in $(seq "$rounds"); do
  for side in every default; do
    rm -rf "$tmp/set_$side"
    flag=""; [ "$side" = every ] && flag=--every-subframe
    start=$(date +%s.%N)
    "$fs" stimuli --actors "$tmp/actors" --out "$tmp/set_$side" --quiet $flag >"$tmp/$side.txt"
    t=$(echo "$(date +%s.%N) - $start" | bc -l)
    times[$side]="${times[$side]} $t"
    printf 'round %d, %-7s: %.1f s wall\n' "$r" "$side" "$t"
  done
done
grep 'motion blur' "$tmp/default.txt" || true
ref=0; frames=0
for m in "$tmp"/set_default/*.mp4; do
  ffmpeg -v error -i "$m" -f rawvideo -pix_fmt rgb24 "$tmp/raw.rgb"
  frames=$((frames + $(stat -c %s "$tmp/raw.rgb") / (480 * 640 * 3)))
  t0=$(date +%s.%N)
  ffmpeg -v error -y -f rawvideo -pix_fmt rgb24 -s 480x640 -r 30 -i "$tmp/raw.rgb" -c:v libx264 \
    -preset veryfast -crf 16 -g 30 -threads 1 -pix_fmt yuv420p -movflags +faststart "$tmp/ref.mp4"
  ref=$(echo "$ref + $(date +%s.%N) - $t0" | bc -l)
  rm -f "$tmp/raw.rgb"
done
median() { tr ' ' '\n' | grep . | sort -n | awk '{a[NR]=$1} END {print (NR%2 ? a[(NR+1)/2] : (a[NR/2]+a[NR/2+1])/2)}'; }
me=$(echo "${times[every]}" | median)
md=$(echo "${times[default]}" | median)
printf 'median: every sub-frame %.1f s, as the motion needs %.1f s, ratio %.3f\n' "$me" "$md" "$(echo "$md / $me" | bc -l)"
printf "ffmpeg's libx264 encode of the set's %d frames: %.1f s; the set takes %.2f times that (every sub-frame: %.2f)\n" \
  "$frames" "$ref" "$(echo "$md / $ref" | bc -l)" "$(echo "$me / $ref" | bc -l)"
measure() {  # PSNR average and SSIM All of $1 against $2
  ffmpeg -i "$1" -i "$2" -lavfi "psnr;[0][1]ssim" -f null - 2>&1 |
    awk '/PSNR/ {for (i=1;i<=NF;i++) if ($i ~ /^average:/) {sub("average:","",$i); p=$i}}
         /SSIM/ {for (i=1;i<=NF;i++) if ($i ~ /^All:/) {sub("All:","",$i); s=$i}} END {print p, s}'
}
for m in "$tmp"/set_every/*.mp4; do
  name=$(basename "$m")
  ffmpeg -v error -y -i "$m" -c:v libx264 -preset veryfast -crf 16 -g 30 -pix_fmt yuv420p "$tmp/again.mp4"
  echo "$name $(measure "$tmp/set_default/$name" "$m") $(measure "$tmp/again.mp4" "$m")"
done >"$tmp/quality.txt"
awk '{p+=$2; s+=$3; q+=$4; t+=$5; if (NR==1 || $2<pm) pm=$2; if (NR==1 || $3<sm) sm=$3;
      if (NR==1 || $4<qm) qm=$4; if (NR==1 || $5<tm) tm=$5}
     END {printf "as the motion needs vs every sub-frame: PSNR %.2f dB mean (lowest movie %.2f), SSIM %.4f (lowest %.4f)\n", p/NR, pm, s/NR, sm;
          printf "one more H.264 generation vs every sub-frame: PSNR %.2f dB mean (lowest %.2f), SSIM %.4f (lowest %.4f)\n", q/NR, qm, t/NR, tm}' "$tmp/quality.txt"
