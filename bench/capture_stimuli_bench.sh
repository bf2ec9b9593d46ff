#!/usr/bin/env bash
# A 24-movie set from blendshape-capture takes against the same set from the built-in C3D
# takes, in one run: each of the 12 built-in takes is solved once (technique A's weights,
# 120 Hz) and written as a blendshape CSV capture (time_s and AU columns, which `stimuli`
# reads as a capture take), then the set is built alternately from the C3D folder and
# from the capture folder, ROUNDS times each. Prints every round, the medians and their
# ratio (capture / C3D; the issue's target: no more than 1).
#   bench/capture_stimuli_bench.sh [ROUNDS=2] [BUILD=build/release]
set -euo pipefail
cd "$(dirname "$0")/.."
rounds=${1:-2}
fs=${2:-build/release}/facestudy
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
"$fs" actors --out "$tmp/actors" --quiet >/dev/null
A=$tmp/actors
mkdir -p "$tmp/captures"
for take in "$A"/mocap/takes/*.c3d; do
  stem=$(basename "$take" .c3d)
  "$fs" solve --basis "$A/mocap/basis" --take "$take" --model "$A/scan" \
    --out "$tmp/captures/$stem.csv" >/dev/null
  rm -f "$tmp/captures/${stem}_head_pose.csv"  # the capture is its weights alone
done
declare -A src=([c3d]="$A/mocap/takes" [capture]="$tmp/captures")
declare -A times=([c3d]="" [capture]="")
for r in $(seq "$rounds"); do
  for side in c3d capture; do
    rm -rf "$tmp/set_$side"
    start=$(date +%s.%N)
    "$fs" stimuli --basis "$A/mocap/basis" --takes "${src[$side]}" --model "$A/scan" \
      --out "$tmp/set_$side" --quiet >/dev/null 2>&1
    t=$(echo "$(date +%s.%N) - $start" | bc -l)
    times[$side]="${times[$side]} $t"
    printf 'round %d, %-7s takes: %.1f s wall, %d movies\n' "$r" "$side" "$t" \
      "$(ls "$tmp/set_$side"/*.mp4 | wc -l)"
  done
done
median() { tr ' ' '\n' | grep . | sort -n | awk '{a[NR]=$1} END {print (NR%2 ? a[(NR+1)/2] : (a[NR/2]+a[NR/2+1])/2)}'; }
mc=$(echo "${times[c3d]}" | median)
mk=$(echo "${times[capture]}" | median)
printf 'median: C3D takes %.1f s, capture takes %.1f s, ratio %.3f\n' "$mc" "$mk" "$(echo "$mk / $mc" | bc -l)"
