#!/usr/bin/env bash
# The stimulus set's wall time against another commit's, in one run: builds `facestudy` of
# COMMIT in a temporary worktree (release), then builds the whole 24-movie set alternately
# with that binary and with BUILD's, ROUNDS times each, each from its own `facestudy actors`
# (so a commit with another built-in face is measured on its own face). Prints every
# round, the medians and their ratio, and whether the two builds' movies are byte for byte
# the same (meaningful only where both have the same built-in actors).
#   bench/stimuli_compare.sh COMMIT [ROUNDS=2] [BUILD=build/release]
set -euo pipefail
cd "$(dirname "$0")/.."
commit=${1:?usage: bench/stimuli_compare.sh COMMIT [ROUNDS] [BUILD]}
rounds=${2:-2}
build=${3:-build/release}
tmp=$(mktemp -d)
cleanup() {
  git worktree remove --force "$tmp/src" >/dev/null 2>&1 || true
  rm -rf "$tmp"
}
trap cleanup EXIT
git worktree add --detach "$tmp/src" "$commit" >/dev/null 2>&1
echo "building facestudy of $(git -C "$tmp/src" log -1 --format='%h %s' | cut -c1-80)"
shared=$(cd .. && pwd)/shared
cmake -S "$tmp/src" -B "$tmp/build" -DCMAKE_BUILD_TYPE=Release -DFACESTUDY_SHARED_DIR="$shared" \
  >"$tmp/configure.log" 2>&1 || { tail -20 "$tmp/configure.log"; exit 1; }
cmake --build "$tmp/build" -j"$(nproc)" --target facestudy >"$tmp/build.log" 2>&1 ||
  { tail -20 "$tmp/build.log"; exit 1; }
declare -A bin=([other]="$tmp/build/facestudy" [this]="$build/facestudy")
declare -A times=([other]="" [this]="")
for side in other this; do "${bin[$side]}" actors --out "$tmp/actors_$side" --quiet >/dev/null; done
for r in $(seq "$rounds"); do
  for side in other this; do
    rm -rf "$tmp/set_$side"
    start=$(date +%s.%N)
    "${bin[$side]}" stimuli --actors "$tmp/actors_$side" --out "$tmp/set_$side" --quiet >/dev/null
    t=$(echo "$(date +%s.%N) - $start" | bc -l)
    times[$side]="${times[$side]} $t"
    printf 'round %d, %-5s (%s): %.1f s wall\n' "$r" "$side" \
      "$([ $side = this ] && echo "$build" || echo "$commit")" "$t"
  done
done
median() { tr ' ' '\n' | grep . | sort -n | awk '{a[NR]=$1} END {print (NR%2 ? a[(NR+1)/2] : (a[NR/2]+a[NR/2+1])/2)}'; }
mo=$(echo "${times[other]}" | median)
mt=$(echo "${times[this]}" | median)
printf 'median: %s %.1f s, this build %.1f s, ratio %.3f\n' "$commit" "$mo" "$mt" "$(echo "$mt / $mo" | bc -l)"
same=0 total=0
for m in "$tmp"/set_other/*.mp4; do
  total=$((total + 1))
  cmp -s "$m" "$tmp/set_this/$(basename "$m")" && same=$((same + 1))
done
echo "movies byte for byte the same: $same of $total"
