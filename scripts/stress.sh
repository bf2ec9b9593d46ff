#!/usr/bin/env bash
# Runs the program's long paths again and again under glibc's heap checks
# (GLIBC_TUNABLES=glibc.malloc.check=3 with glibc's libc_malloc_debug.so preloaded, which
# since glibc 2.34 is what makes the tunable do anything; a fresh MALLOC_PERTURB_ each run),
# so that heap corruption that a single run survives ends a run instead. A canary first
# overruns a heap block under the same settings: if that does not abort, the checks
# are off and the script stops (exit 2) rather than report runs that checked nothing.
# Then: `facestudy demo` DEMOS times, `analyze` ANALYSES times over studies of varied
# size, design and seed, and `stimuli` on four takes STIMULI times. Ends with a count of runs and crashes (a signal, or glibc's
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
# glibc's malloc debugging library (libc6 ships it since glibc 2.34; before, the tunable
# works without it). ldconfig lives in /sbin, which a user's PATH may lack.
PATH=$PATH:/sbin:/usr/sbin
debug_lib=$(ldconfig -p 2>/dev/null | awk '/libc_malloc_debug\.so\.0 \(libc6,/{print $NF; exit}')
[ -n "$debug_lib" ] && [ -f "$debug_lib" ] || debug_lib=
heap_checked() {
  LD_PRELOAD="$debug_lib" GLIBC_TUNABLES=glibc.malloc.check=3 \
    MALLOC_PERTURB_=$((RANDOM % 255 + 1)) "$@"
}
# The canary: the byte just past a 24-byte block flipped (whatever glibc's check byte
# there is, it changes), then the block freed. Checked, free() aborts. Built without
# optimisation or fortification, so that only the heap checks can catch it.
printf '%s\n' '#include <stdlib.h>' 'int main(void) { char* p = malloc(24);' \
  '  ((volatile char*)p)[24] ^= 0xff; free(p); return 0; }' |
  cc -O0 -U_FORTIFY_SOURCE -x c - -o "$tmp/canary" ||
  { echo "stress: cannot build the canary (cc)"; exit 2; }
heap_checked "$tmp/canary" >/dev/null 2>&1
canary=$?
[ $canary -gt 128 ] || {
  echo "stress: a heap overrun went unnoticed (exit $canary; preloaded: ${debug_lib:-nothing}):" \
    "the heap checks are off"
  exit 2
}
echo "heap checks on: ${debug_lib:-glibc itself}, glibc.malloc.check=3" \
  "(the canary's overrun aborted: $canary)"
# One run under the heap checks; a status above 128 is a signal (glibc aborts are 134).
run() {
  local what=$1; shift
  runs=$((runs + 1))
  heap_checked "$@" >"$tmp/out" 2>&1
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
