#!/usr/bin/env bash
# The presenter's decoding benchmark: two 480 x 640 H.264 clips decoded on one core
# (taskset -c 0), by our reader and, in the same run, by ffmpeg's own single-threaded
# decoder converting to BGRA (10 loops of the clip, so its start-up hardly counts). Uses the Happy pair of a stimulus set.
#   bench/playback_bench.sh [STIMULUS_SET] [build/release]
set -euo pipefail
cd "$(dirname "$0")/.."
set_dir=${1:-results/demo/stimuli}
build=${2:-build/release}
a="$set_dir/happy_A.mp4"
b="$set_dir/happy_B.mp4"
[ -f "$a" ] && [ -f "$b" ] || {
  echo "no $a / $b: run ./build/release/facestudy demo first, or give a stimulus set" >&2
  exit 2
}
taskset -c 0 "$build/bench/playback_bench" "$a" "$b"
for clip in "$a" "$b"; do
  runs=()
  for _ in 1 2 3 4 5 6 7; do
    t0=$(date +%s.%N)
    taskset -c 0 ffmpeg -v error -threads 1 -stream_loop 9 -i "$clip" -pix_fmt bgra -f null -
    t1=$(date +%s.%N)
    runs+=("$(echo "$t1 - $t0" | bc -l)")
  done
  median=$(printf '%s\n' "${runs[@]}" | sort -g | sed -n 4p)
  frames=$(ffprobe -v error -count_frames -select_streams v:0 -show_entries stream=nb_read_frames \
    -of csv=p=0 "$clip")
  frames=$((frames * 10))
  printf 'ffmpeg -threads 1 %s (10 loops): %d frames in %.3f s = %.0f frames/s (start-up included)\n' \
    "$clip" "$frames" "$median" "$(echo "$frames / $median" | bc -l)"
done
