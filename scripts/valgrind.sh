#!/usr/bin/env bash
# The release program under valgrind's memcheck: analyze, simulate, export and serve (with
# five participants of bench/serve_load), and a short stimuli run: the first second of one
# take (converted to a marker CSV and cut to 120 frames), both techniques, one worker.
# llvmpipe's JIT writes the code it runs: memcheck follows it with --smc-check=all-non-file,
# and LP_NUM_THREADS=0 keeps the rasterizer on the drawing thread (memcheck serialises
# threads anyway). Any memcheck error fails the command it ran in (--error-exitcode).
# Prints one line per command and a closing "N passed, N failed" line.
#
# usage: scripts/valgrind.sh [BUILD=build/release]   (the stimuli run takes about 7 minutes)
set -uo pipefail
cd "$(dirname "$0")/.."
build=${1:-build/release}
fs=$build/facestudy
command -v valgrind >/dev/null || { echo "skip: valgrind is not installed (apt-get install valgrind)"; exit 77; }
[ -x "$fs" ] && [ -x "$build/bench/serve_load" ] || { echo "build $fs and serve_load first"; exit 2; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
vg=(valgrind --tool=memcheck --error-exitcode=99 --suppressions=tests/valgrind.supp -q)
# Debian's FFmpeg brings in libjxl and with it Highway (libhwy), whose start-up code times
# itself with RDTSCP. Valgrind decodes RDTSCP only where the CPU's CPUID reports it; a
# virtual machine may hide it (the instruction still runs natively), and then every
# command dies under memcheck with SIGILL before main. There, a one-line stand-in for
# hwy::platform::TimerResolution (used only by Highway's benchmark timers, nothing of
# facestudy's or of the codecs' output) is preloaded under memcheck.
if ! grep -qw rdtscp /proc/cpuinfo; then
  printf '%s\n' '#include <cstdint>' 'namespace hwy { namespace platform {' \
    'uint64_t TimerResolution() { return 1; } } }' |
    c++ -O2 -shared -fPIC -x c++ - -o "$tmp/hwy_timer.so" ||
    { echo "valgrind: cannot build the RDTSCP stand-in (c++)"; exit 2; }
  vg=(env LD_PRELOAD="$tmp/hwy_timer.so" "${vg[@]}")
  echo "this CPU does not report RDTSCP: Highway's start-up timer is replaced under memcheck"
fi
passed=0 failed=0
step() {
  local name=$1; shift
  local t0=$SECONDS
  if "$@" >"$tmp/$name.log" 2>&1; then
    passed=$((passed + 1)); echo "ok: $name under memcheck ($((SECONDS - t0)) s)"
  else
    failed=$((failed + 1)); echo "FAIL: $name under memcheck:"; grep -m 20 "==" "$tmp/$name.log" || tail -5 "$tmp/$name.log"
  fi
}
"$fs" actors --out "$tmp/actors" --quiet
mkdir -p "$tmp/one" "$tmp/four"
"$fs" convert "$tmp/actors/mocap/takes/happy.c3d" "$tmp/happy.csv" >/dev/null
head -n 121 "$tmp/happy.csv" >"$tmp/one/happy.csv"
for t in happy sad surprise agreement_yes; do cp "$tmp/actors/mocap/takes/$t.c3d" "$tmp/four/"; done
"$fs" stimuli --basis "$tmp/actors/mocap/basis" --takes "$tmp/four" --model "$tmp/actors/scan" --out "$tmp/set" --quiet
sed -e 's/^stimuli = .*//' -e 's/"Happy", "Sad", "Surprise", "Agreement Yes"/"happy", "sad", "surprise", "agreement_yes"/' \
  protocols/quick.toml >"$tmp/quick.toml"
step simulate "${vg[@]}" "$fs" simulate --protocol "$tmp/quick.toml" --stimuli "$tmp/set" --study "$tmp/study" --participants 5 --seed 2
step export "${vg[@]}" "$fs" export --study "$tmp/study" --out "$tmp/export"
step analyze "${vg[@]}" "$fs" analyze --study "$tmp/study" --out "$tmp/analysis"
serve() {
  local port
  port=$(python3 -c 'import socket; s=socket.socket(); s.bind(("127.0.0.1",0)); print(s.getsockname()[1])')
  "${vg[@]}" "$fs" serve --protocol "$tmp/quick.toml" --stimuli "$tmp/set" --study "$tmp/online" --port "$port" --quiet >"$tmp/serve.out" 2>&1 &
  local pid=$!
  for _ in $(seq 300); do grep -q serving "$tmp/serve.out" && break; sleep 1; done
  "$build/bench/serve_load" "$port" "$tmp/online" --participants 5 --think-ms 50
  local load=$?
  kill -TERM $pid
  wait $pid
  local rc=$?
  cat "$tmp/serve.out"
  [ $load -eq 0 ] && [ $rc -eq 0 ]
}
step serve serve
step stimuli env LP_NUM_THREADS=0 "${vg[@]}" --smc-check=all-non-file "$fs" stimuli --basis "$tmp/actors/mocap/basis" \
  --takes "$tmp/one" --model "$tmp/actors/scan" --out "$tmp/set1" --render-threads 1 --quiet
echo "valgrind: $passed passed, $failed failed"
[ "$failed" -eq 0 ]
