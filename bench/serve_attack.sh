#!/usr/bin/env bash
# facestudy serve under attack: the attacks of bench/serve_attack.py (64 slow-header
# connections, 1,000-range GETs, chunked and length-less 300 MB bodies, 10,000-header
# requests, join floods from four addresses), each from its own loopback address, run
# while 50 participants (serve_load, from 127.0.0.1) play the quick protocol at human
# pace (1.5 s between trials). The server runs with its default limits. Reports the
# server's peak RSS (VmHWM), the participants' trial POST latency and whether every
# acknowledged trial is stored once; exits 1 when a target is missed:
#   RSS < 256 MB, p99 <= 50 ms, 0 lost or duplicated.
# Only loopback addresses are contacted; every loop is bounded in time.
#
# usage: bench/serve_attack.sh [BUILD=build/release] [STIMULI=results/stimuli] [PARTICIPANTS=50]
set -euo pipefail
build=${1:-build/release}
stimuli=${2:-results/stimuli}
n=${3:-50}
here=$(cd "$(dirname "$0")/.." && pwd)
fs="$build/facestudy"
load="$build/bench/serve_load"
[ -x "$load" ] || { echo "build serve_load first: cmake --build $build --target serve_load"; exit 2; }
[ -f "$stimuli/manifest.json" ] || { echo "no stimulus set in $stimuli (facestudy stimuli)"; exit 2; }
tmp=$(mktemp -d)
trap 'kill $pid $attack 2>/dev/null || true; rm -rf "$tmp"' EXIT
echo "machine: $(nproc) cores, $(uname -r); server: $("$fs" --version)"
port=$(python3 -c 'import socket; s=socket.socket(); s.bind(("127.0.0.1",0)); print(s.getsockname()[1])')
"$fs" serve --protocol "$here/protocols/quick.toml" --stimuli "$stimuli" --study "$tmp/study" \
  --port "$port" --quiet >"$tmp/serve.log" 2>&1 &
pid=$!
for _ in $(seq 50); do grep -q serving "$tmp/serve.log" && break; sleep 0.1; done
# The attacks last as long as the participants play (at most 10 minutes).
python3 "$here/bench/serve_attack.py" "$port" 600 >"$tmp/attack.log" 2>&1 &
attack=$!
sleep 3
peak=0
( while kill -0 $pid 2>/dev/null; do
    r=$(awk '/VmRSS/ {print $2}' /proc/$pid/status 2>/dev/null || echo 0)
    echo "$r"; sleep 0.2
  done >"$tmp/rss.log" ) &
sampler=$!
status=0
"$load" "$port" "$tmp/study" --participants "$n" --think-ms 1500 --server-pid "$pid" \
  | tee "$tmp/load.log" || status=1
kill -TERM $attack
wait $attack || true
cat "$tmp/attack.log"
hwm=$(awk '/VmHWM/ {print $2}' /proc/$pid/status)
kill -TERM $pid
wait $pid || true
kill $sampler 2>/dev/null || true
tail -1 "$tmp/serve.log"
p99=$(sed -n 's/.*p99 \([0-9.]*\),.*/\1/p' "$tmp/load.log")
printf 'server peak RSS (VmHWM) %.1f MB (target < 256); participants p99 %s ms (target <= 50)\n' \
  "$(echo "$hwm / 1024" | bc -l)" "$p99"
[ "$hwm" -lt $((256 * 1024)) ] || { echo "MISSED: RSS"; status=1; }
awk -v p="$p99" 'BEGIN { exit !(p <= 50) }' || { echo "MISSED: p99"; status=1; }
grep -q "none lost, none twice" "$tmp/load.log" || { echo "MISSED: trials lost or twice"; status=1; }
exit $status
