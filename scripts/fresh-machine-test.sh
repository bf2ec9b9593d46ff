#!/usr/bin/env bash
# The README's two Quick-start commands, run as a new user would: in a fresh Debian 12
# root made by debootstrap (no compiler, no libraries, no build packages), on a fresh
# clone of this checkout's HEAD, with ../shared beside it when this checkout has one.
#
#   sudo scripts/fresh-machine-test.sh ROOT_DIR [LOG_DIR]
#
# Needs root, debootstrap and the Debian archive (apt-get install debootstrap). Takes
# 20-30 minutes on 2 cores: about 5 to make the root, then the two commands exactly as
# the README's Quick start writes them (package installation is part of the first).
# Not part of CI (.ci/run): CI's machine already has the packages. Prints one line per
# step and the times; exits non-zero when either command fails.
set -euo pipefail

if [ $# -lt 1 ]; then
  echo "usage: $0 ROOT_DIR [LOG_DIR]" >&2
  exit 2
fi
root=$(realpath -m "$1")
logs=$(realpath -m "${2:-$root.logs}")
here=$(cd "$(dirname "$0")/.." && pwd)
mirror=${FACESTUDY_MIRROR:-http://deb.debian.org/debian}

if [ "$(id -u)" -ne 0 ]; then
  echo "$0: must run as root (debootstrap and chroot)" >&2
  exit 2
fi
command -v debootstrap >/dev/null || {
  echo "$0: debootstrap is missing: apt-get install debootstrap" >&2
  exit 2
}
mkdir -p "$logs"

mounted=()
cleanup() {
  for ((i = ${#mounted[@]} - 1; i >= 0; i--)); do umount -l "${mounted[i]}" 2>/dev/null || true; done
}
trap cleanup EXIT

step() { printf '%s  %s\n' "$(date +%H:%M:%S)" "$*"; }

if [ ! -x "$root/bin/bash" ]; then
  step "debootstrap bookworm (minbase) into $root"
  debootstrap --variant=minbase bookworm "$root" "$mirror" >"$logs/debootstrap.log" 2>&1
fi
cp /etc/resolv.conf "$root/etc/resolv.conf"
# The host's certificate bundle, for node: where the host reaches the npm registry through
# a TLS proxy whose authority it trusts (a sandbox, a company network), npm in the new
# root needs the same trust, as it needs the host's resolv.conf. The project adds no
# authority of its own; a machine with a direct connection needs neither.
cp /etc/ssl/certs/ca-certificates.crt "$root/etc/host-ca-certificates.crt"
for m in proc sys dev dev/pts; do
  mkdir -p "$root/$m"
  mount --bind "/$m" "$root/$m"
  mounted+=("$root/$m")
done

step "what the new root has: $(chroot "$root" dpkg-query -W -f='${Package}\n' | wc -l) packages;" \
  "g++: $(chroot "$root" sh -c 'command -v g++ || echo none'), cmake: $(chroot "$root" sh -c 'command -v cmake || echo none')"

work="$root/home/user"
rm -rf "$work" && mkdir -p "$work"
git clone -q "$here" "$work/facestudy"
if [ -d "$here/../shared" ]; then cp -r "$here/../shared" "$work/shared"; fi
step "fresh clone of $(git -C "$here" rev-parse --short HEAD) at /home/user/facestudy"

# The two commands, copied out of the README so that the test follows what it says.
first=$(awk '/^## Quick start/{q=1} q && /^```sh/{getline; print; exit}' "$here/README.md")
second=$(awk '/^## Quick start/{q=1} q && /^```sh/{n++; if (n == 2) {getline; print; exit}}' "$here/README.md")
[ -n "$first" ] && [ -n "$second" ] || {
  echo "$0: README.md: no two sh blocks under '## Quick start'" >&2
  exit 1
}

status=0
run() {
  local name=$1 command=$2 start end
  step "$name: $command"
  start=$(date +%s)
  # FACESTUDY_REQUIRE_REFERENCES=1: a comparison with R or a validator that cannot run
  # fails here instead of skipping, so a pass shows that every reference ran.
  if chroot "$root" /usr/bin/env -i HOME=/root PATH=/usr/sbin:/usr/bin:/sbin:/bin TERM=dumb \
    FACESTUDY_REQUIRE_REFERENCES=1 NODE_EXTRA_CA_CERTS=/etc/host-ca-certificates.crt \
    bash -c "cd /home/user/facestudy && $command" >"$logs/$name.log" 2>&1; then
    end=$(date +%s)
    step "$name: passed in $((end - start)) s (log: $logs/$name.log)"
  else
    end=$(date +%s)
    step "$name: FAILED after $((end - start)) s; last lines of $logs/$name.log:"
    tail -n 20 "$logs/$name.log"
    status=1
  fi
}
run first "$first"
run second "$second"
tail -n 3 "$logs/second.log"
step "ctest's skipped tests: $(grep -cE '\*\*\*Skipped' "$logs/second.log" || true)"
exit $status
