#!/usr/bin/env bash
# Runs the program's long paths again and again under glibc's heap checks
# (GLIBC_TUNABLES=glibc.malloc.check=3, a fresh MALLOC_PERTURB_ each run), so that heap
# corruption that a single run survives ends a run instead: `facestudy demo` DEMOS times,
# `analyze` ANALYSES times over studies of varied size, design and seed, and `stimuli` on
# four takes STIMULI times. Ends with a count of runs and crashes (a signal, or glibc's
# abort); exits 1 if any run crashed or failed.
#
# usage: scripts/stress.sh [BUILD=build/release] [DEMOS=20] [ANALYSES=500] [STIMULI=20]
set -uo pipefail
cd "$(dirname "$0")/.."
source scripts/four_takes.sh
build=${1:-build/release}
demos=${2:-20}
analyses=${3:-500}
stimuli=${4:-20}
fs="$build/facestudy"
[ -x "$fs" ] || { echo "no $fs: build it first (cmake --preset release && cmake --build --preset release)"; exit 2; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
runs=0 crashes=0 failures=0
# One run under the heap checks; a status above 128 is a signal (glibc aborts are 134).
run() {
  local what=$1; shift
  runs=$((runs + 1))
  GLIBC_TUNABLES=glibc.malloc.check=3 MALLOC_PERTURB_=$((RANDOM % 255 + 1)) "$@" >"$tmp/out" 2>&1
  local rc=$?
  if [ $rc -gt 128 ]; then
    crashes=$((crashes + 1)); echo "CRASH ($rc) in $what:"; tail -5 "$tmp/out"
  elif [ $rc -ne 0 ]; then
    failures=$((failures + 1)); echo "FAILED ($rc) in $what:"; tail -3 "$tmp/out"
  fi
}
t0=$SECONDS
"$fs" actors --out "$tmp/actors" >/dev/null
four_takes "$tmp/actors" "$tmp/four"
for i in $(seq "$stimuli"); do
  run "stimuli #$i" "$fs" stimuli --basis "$tmp/actors/mocap/basis" --takes "$tmp/four" \
    --model "$tmp/actors/scan" --out "$tmp/set" --quiet
done
echo "stimuli on 4 takes: $stimuli runs ($((SECONDS - t0)) s)"
t1=$SECONDS
[ -f "$tmp/set/manifest.json" ] || "$fs" stimuli --basis "$tmp/actors/mocap/basis" \
  --takes "$tmp/four" --model "$tmp/actors/scan" --out "$tmp/set" --quiet >/dev/null
# Studies of varied size and seed (and so varied degenerate cells), each analysed in turn.
for i in $(seq "$analyses"); do
  if [ $((i % 25)) -eq 1 ]; then
    n=$(( (i / 25) % 6 + 2 )); blocks=$(( 2 * ((i / 25) % 3 + 1) ))  # even: A left in half
    four_take_protocol "$tmp/p.toml" stress "$blocks" "$i"
    rm -rf "$tmp/study"
    "$fs" simulate --protocol "$tmp/p.toml" --stimuli "$tmp/set" --study "$tmp/study" \
      --participants "$n" --seed "$i" >/dev/null 2>"$tmp/sim.err" ||
      { echo "simulate $i failed: $(tail -1 "$tmp/sim.err")"; failures=$((failures + 1)); }
  fi
  run "analyze #$i" "$fs" analyze --study "$tmp/study" --out "$tmp/analysis" --no-mixed-model
done
echo "analyze: $analyses runs ($((SECONDS - t1)) s)"
t2=$SECONDS
for i in $(seq "$demos"); do
  run "demo #$i" "$fs" demo --out "$tmp/demo"
done
echo "demo: $demos runs ($((SECONDS - t2)) s)"
echo "stress: $runs runs, $crashes crashes, $failures other failures, $((SECONDS - t0)) s"
echo "stress: $((runs - crashes - failures)) passed, $((crashes + failures)) failed"
[ $crashes -eq 0 ] && [ $failures -eq 0 ]
