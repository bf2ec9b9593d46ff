#!/usr/bin/env bash
# facestudy serve under load: 200 participants at once against one server on this
# machine, twice: with no think time (every participant posts its next trial the moment
# the last is acknowledged: 200 requests in flight) and with 1.5 s between trials (as
# people answer). Each run uses a fresh study; serve_load checks the store afterwards.
#
# usage: bench/serve_bench.sh [BUILD=build/release] [STIMULI=results/stimuli] [PARTICIPANTS=200]
set -euo pipefail
build=${1:-build/release}
stimuli=${2:-results/stimuli}
n=${3:-200}
here=$(cd "$(dirname "$0")/.." && pwd)
fs="$build/facestudy"
load="$build/bench/serve_load"
[ -x "$load" ] || { echo "build serve_load first: cmake --build $build --target serve_load"; exit 2; }
[ -f "$stimuli/manifest.json" ] || { echo "no stimulus set in $stimuli (facestudy stimuli)"; exit 2; }
status=0
tmp=$(mktemp -d)
trap 'kill $pid 2>/dev/null || true; rm -rf "$tmp"' EXIT
echo "machine: $(nproc) cores, $(uname -r); server: $("$fs" --version)"
for think in 0 1500; do
  port=$(python3 -c 'import socket; s=socket.socket(); s.bind(("127.0.0.1",0)); print(s.getsockname()[1])')
  # One address for all: the limits per address are lifted (serve_attack.sh keeps them).
  "$fs" serve --protocol "$here/protocols/quick.toml" --stimuli "$stimuli" --study "$tmp/study$think" \
    --port "$port" --rate-per-address 100000 --joins-per-address 100000 --max-connections-per-address 100000 --quiet >"$tmp/serve$think.log" 2>&1 &
  pid=$!
  for _ in $(seq 50); do grep -q serving "$tmp/serve$think.log" && break; sleep 0.1; done
  "$load" "$port" "$tmp/study$think" --participants "$n" --think-ms "$think" --server-pid "$pid" || status=1
  kill -TERM $pid
  wait $pid || true
  tail -1 "$tmp/serve$think.log"
done
exit $status
