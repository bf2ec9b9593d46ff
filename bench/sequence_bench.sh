#!/usr/bin/env bash
# A vertex-sequence take against an AU take of as many vertices, in one run: the built-in
# take happy.c3d is rendered as a set (techniques A and B: 2 movies), and two vertex
# sequences on the same scan mesh (scripts/obj_to_sequence.py, as many movie frames as
# the take's) are rendered as a sequence set (2 methods: 2 movies), alternately, ROUNDS
# times each. Prints each round's wall time per movie frame, the medians and their ratio
# (sequence / AU; the issue's target: no more than 1).
#   bench/sequence_bench.sh [ROUNDS=3] [BUILD=build/release]
set -euo pipefail
cd "$(dirname "$0")/.."
rounds=${1:-3}
fs=${2:-build/release}/facestudy
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
"$fs" actors --out "$tmp/actors" --quiet >/dev/null
A=$tmp/actors
mkdir -p "$tmp/take" "$tmp/seq/one" "$tmp/seq/two"
cp "$A/mocap/takes/happy.c3d" "$tmp/take/"
"$fs" stimuli --basis "$A/mocap/basis" --takes "$tmp/take" --model "$A/scan" \
  --out "$tmp/au" --quiet >/dev/null 2>&1
frames=$(python3 -c "import json,sys; print(json.load(open(sys.argv[1]))['expressions'][0]['frames'])" "$tmp/au/manifest.json")
python3 scripts/obj_to_sequence.py "$A/scan/neutral.obj" "$tmp/seq/one/happy.npy" "$frames" 30 8
python3 scripts/obj_to_sequence.py "$A/scan/neutral.obj" "$tmp/seq/two/happy.npy" "$frames" 30 4
vertices=$(grep -c '^v ' "$A/scan/neutral.obj")
echo "$vertices vertices, 2 movies of $frames frames each side"
declare -A times=([au]="" [sequence]="")
for r in $(seq "$rounds"); do
  for side in au sequence; do
    rm -rf "$tmp/set"
    start=$(date +%s.%N)
    if [ "$side" = au ]; then
      "$fs" stimuli --basis "$A/mocap/basis" --takes "$tmp/take" --model "$A/scan" \
        --out "$tmp/set" --quiet >/dev/null 2>&1
    else
      "$fs" stimuli sequences "$tmp/seq" --template "$A/scan/neutral.obj" --units mm --fps 30 \
        --out "$tmp/set" --quiet >/dev/null 2>&1
    fi
    t=$(echo "($(date +%s.%N) - $start) * 1000 / (2 * $frames)" | bc -l)
    times[$side]="${times[$side]} $t"
    printf 'round %d, %-8s take: %.1f ms per movie frame\n' "$r" "$side" "$t"
  done
done
median() { tr ' ' '\n' | grep . | sort -n | awk '{a[NR]=$1} END {print (NR%2 ? a[(NR+1)/2] : (a[NR/2]+a[NR/2+1])/2)}'; }
ma=$(echo "${times[au]}" | median)
ms=$(echo "${times[sequence]}" | median)
printf 'median: AU take %.1f ms, vertex-sequence take %.1f ms per frame, ratio %.3f\n' "$ma" "$ms" "$(echo "$ms / $ma" | bc -l)"
