#!/usr/bin/env bash
# The test command, N times in a row, while a CPU hog (one busy loop per HOGS, default
# one: half of a 2-core machine) runs beside it, as on a busy CI machine. A test that
# depends on how fast the machine runs fails here first. Prints one line per run and a
# closing "N passed, N failed" line; exits 1 if any run failed.
#
# usage: scripts/ci_repeat.sh [N=5] [HOGS=1]    (after cmake --preset ci && cmake --build --preset ci)
set -uo pipefail
cd "$(dirname "$0")/.."
n=${1:-5}
hogs=${2:-1}
[ -d build/ci ] || { echo "build the ci preset first: cmake --preset ci && cmake --build --preset ci"; exit 2; }
pids=()
for _ in $(seq "$hogs"); do
  ( end=$((SECONDS + 36000)); while [ $SECONDS -lt $end ]; do :; done ) &
  pids+=($!)
done
trap 'kill "${pids[@]}" 2>/dev/null' EXIT
passed=0 failed=0
log=$(mktemp -d)
for i in $(seq "$n"); do
  t0=$SECONDS
  if ctest --preset ci >"$log/run$i.log" 2>&1; then
    passed=$((passed + 1)); verdict=passed
  else
    failed=$((failed + 1)); verdict=FAILED
  fi
  echo "run $i of $n: $verdict in $((SECONDS - t0)) s with $hogs CPU hog(s): $(grep -E 'tests passed|tests failed' "$log/run$i.log" | tail -1)"
  [ $verdict = FAILED ] && grep -E '^\s+[0-9]+ - ' "$log/run$i.log" | sed 's/^/  failed: /'
done
echo "logs: $log"
echo "ci_repeat: $passed passed, $failed failed"
[ "$failed" -eq 0 ]
