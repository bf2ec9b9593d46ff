#!/usr/bin/env bash
# The sanitizer runs: AddressSanitizer + UBSan (preset asan, -O1) over every test and a short
# end-to-end (a 4-take stimulus set, simulate, export, analyze, and serve with two
# browser sessions), and ThreadSanitizer (preset tsan) over the threaded parts: the web
# server, the encoder thread, the decoder threads, the presenter, and the same serve
# run. Each build is its own folder (build/asan, build/tsan). Prints a closing
# "N passed, N failed" line; exits 1 on any sanitizer report or failure.
#
# `threads` is the part CI runs (ctest sanitize.threads): the tsan build of the threaded
# parts' unit tests, and those tests.
#
# usage: scripts/sanitize.sh [asan|tsan|threads|all=all]
set -uo pipefail
cd "$(dirname "$0")/.."
which=${1:-all}
here=$(pwd)
source scripts/four_takes.sh
passed=0 failed=0
step() {  # step NAME command...: one line, counted
  local name=$1; shift
  local t0=$SECONDS
  if "$@" >"$log/$name.log" 2>&1; then
    passed=$((passed + 1)); echo "ok: $name ($((SECONDS - t0)) s)"
  else
    failed=$((failed + 1)); echo "FAIL: $name ($((SECONDS - t0)) s), log $log/$name.log:"; tail -20 "$log/$name.log"
  fi
}
log=$(mktemp -d)
# The end-to-end on one build: actors, 4 takes rendered, a study simulated, exported and
# analysed, and the browser test's serve run (two chromium sessions, reload, kill -9).
end_to_end() {
  local fs=$1 out=$2
  rm -rf "$out"; mkdir -p "$out/four"
  "$fs" actors --out "$out/actors" --quiet || return 1
  four_takes "$out/actors" "$out/four"
  "$fs" stimuli --basis "$out/actors/mocap/basis" --takes "$out/four" --model "$out/actors/scan" \
    --out "$out/set" --quiet || return 1
  four_take_protocol "$out/p.toml" sanitize 2 4
  "$fs" simulate --protocol "$out/p.toml" --stimuli "$out/set" --study "$out/study" --participants 6 --seed 3 || return 1
  "$fs" export --study "$out/study" --out "$out/export" || return 1
  "$fs" analyze --study "$out/study" --out "$out/analysis" || return 1
}
if [ "$which" = asan ] || [ "$which" = all ]; then
  export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
  export LSAN_OPTIONS=suppressions=$here/tests/lsan.supp:print_suppressions=0
  step asan.build bash -c "cmake --preset asan && cmake --build --preset asan"
  # Mesa unloads its DRI driver when a window's X display closes. The driver, or a library
  # it brings in (LLVM among them), holds process-lifetime allocations whose only pointers
  # lie in its own globals; once it is unmapped, LeakSanitizer reports them as leaked (112
  # bytes in 2 callocs, frames past the program's end, in every `run` that opens a
  # window). Preloaded, the driver stays mapped until the leak check and nothing is
  # reported; a leak of facestudy's own is reported as before.
  dri=$(ls /usr/lib/*/dri/swrast_dri.so 2>/dev/null | head -1)
  keep_driver=()
  [ -n "$dri" ] && keep_driver=(env LD_PRELOAD="$dri" ASAN_OPTIONS="$ASAN_OPTIONS:verify_asan_link_order=0")
  step asan.ctest "${keep_driver[@]}" ctest --preset asan
  ASAN_OPTIONS=detect_leaks=0:abort_on_error=1 step asan.end_to_end end_to_end build/asan/facestudy "$log/asan_e2e"
  # (ctest's web.browser ran serve with two browser sessions on this build already)
  unset ASAN_OPTIONS UBSAN_OPTIONS LSAN_OPTIONS
fi
if [ "$which" = tsan ] || [ "$which" = threads ] || [ "$which" = all ]; then
  export TSAN_OPTIONS="halt_on_error=1 second_deadlock_stack=1 suppressions=$here/tests/tsan.supp"
  targets="web_tests playback_tests present_tests video_tests"
  [ "$which" = threads ] || targets="$targets facestudy"
  step tsan.build bash -c "cmake --preset tsan >/dev/null && cmake --build --preset tsan --target $targets"
  step tsan.web build/tsan/tests/web_tests
  step tsan.playback build/tsan/tests/playback_tests
  step tsan.present build/tsan/tests/present_tests
  step tsan.encoder build/tsan/tests/video_tests
fi
if [ "$which" = tsan ] || [ "$which" = all ]; then
  step tsan.end_to_end end_to_end build/tsan/facestudy "$log/tsan_e2e"
  step tsan.serve_browsers python3 tests/web/browser_test.py build/tsan/facestudy
fi
unset TSAN_OPTIONS
echo "logs: $log"
echo "sanitize: $passed passed, $failed failed"
[ "$failed" -eq 0 ]
