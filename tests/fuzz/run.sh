#!/usr/bin/env bash
# Builds the libFuzzer targets (preset `fuzz`, clang) and runs each for SECONDS (default
# 60), seeded with the built-in data set and the vendor C3D files when present.
# Crashes are left as tests/fuzz/crash-* files: turn each into a regression test.
set -euo pipefail
cd "$(dirname "$0")/../.."
seconds=${1:-60}
cmake --preset fuzz >/dev/null
cmake --build --preset fuzz
corpus=tests/fuzz/corpus
mkdir -p $corpus-c3d $corpus-trc $corpus-obj
if [ ! -d results/fuzz-seed ]; then build/release/facestudy actors --out results/fuzz-seed --quiet 2>/dev/null || true; fi
cp results/fuzz-seed/mocap/basis/AU0[1-5].c3d $corpus-c3d/ 2>/dev/null || true
cp ../shared/data/c3d/Optotrak.c3d $corpus-c3d/ 2>/dev/null || true
[ -f results/fuzz-seed/mocap/basis/AU01.c3d ] && build/release/facestudy convert results/fuzz-seed/mocap/basis/AU01.c3d $corpus-trc/seed.trc >/dev/null 2>&1 || true
head -c 20000 results/fuzz-seed/scan/neutral.obj > $corpus-obj/seed.obj 2>/dev/null || true
for t in c3d trc obj; do
  echo "== fuzz_$t for ${seconds}s"
  build/fuzz/tests/fuzz/fuzz_$t -max_total_time="$seconds" -max_len=65536 \
    -artifact_prefix=tests/fuzz/crash-$t- $corpus-$t 2>&1 | tail -3
done
