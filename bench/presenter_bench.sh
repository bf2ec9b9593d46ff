#!/usr/bin/env bash
# The presenter's timing benchmark (the runner issue's figures): one full curio2006
# session (72 trials, 90 Hz, paced: Xvfb has no vsync) of a simulated participant in the
# real window on a fresh Xvfb, answering at the observer model's reaction times (about
# 2.5 minutes), then, from the study database: dropped refreshes over the
# session (target 0), trials repeated for drops, and the work per refresh (texture
# upload + draw + swap call, without the pacing wait; target under 2 ms), median of the
# trials' medians and the worst refresh. Keep the machine otherwise idle. By default the
# presenter and Xvfb run at real-time priority (SCHED_FIFO 10, --realtime; as root);
# PRIORITY=normal runs both at normal priority, for comparison. Then the references
# (bench/pacing_bench), each as long as the session: a window on the same Xvfb that only
# clears and swaps at the same deadlines, and a thread that only wakes at them, their drops
# counted by the same rule: what they drop is the machine's, not the presenter's.
#   [PRIORITY=normal] bench/presenter_bench.sh [STIMULUS_SET] [build/release]
set -euo pipefail
cd "$(dirname "$0")/.."
set_dir=${1:-results/demo/stimuli}
build=${2:-build/release}
[ -f "$set_dir/manifest.json" ] || {
  echo "no $set_dir/manifest.json: run ./build/release/facestudy demo first, or give a stimulus set" >&2
  exit 2
}
tmp=$(mktemp -d)
disp=""
for n in $(seq 70 89); do [ -e "/tmp/.X$n-lock" ] || { disp=":$n"; break; }; done
rt=()
flag=()
if [ "${PRIORITY:-realtime}" != normal ]; then rt=(chrt -f 10) flag=(--realtime); fi
"${rt[@]}" Xvfb "$disp" -screen 0 1280x1024x24 >/dev/null 2>&1 &
xvfb=$!
trap 'kill $xvfb 2>/dev/null; rm -rf "$tmp"' EXIT
sleep 1.5
start=$(date +%s)
DISPLAY=$disp "$build/facestudy" simulate --protocol protocols/curio2006.toml --stimuli "$set_dir" \
  --study "$tmp/study" --participants 1 --seed 1 --visual --timing-policy paced-ok --full-rt "${flag[@]}"
session_s=$(($(date +%s) - start))
echo "session: $session_s s wall"
python3 - "$tmp/study/study.sqlite" <<'PY'
import sqlite3, statistics, sys
db = sqlite3.connect(sys.argv[1])
rows = db.execute("SELECT refreshes_shown, refreshes_dropped, work_ms_median, work_ms_max, interval_ms_max, "
                  "decoder_underruns, work_ms_median_new_frame FROM frame_timing").fetchall()
mode, source, hz, deg, sched, back = db.execute(
    "SELECT timing_mode, timestamp_source, measured_refresh_hz, pair_width_deg, scheduling, back_buffer "
    "FROM sessions").fetchone()
repeats = db.execute("SELECT COUNT(*) FROM planned_trials WHERE repeat_of IS NOT NULL").fetchone()[0]
print(f"timing {mode}, timestamps: {source}, pair shown at {deg:.1f} deg, presenter scheduling: {sched}, "
      f"back buffer {back}")
print(f"trials shown {len(rows)} (of them repeats {repeats}), refreshes {sum(r[0] for r in rows)}, "
      f"dropped refreshes {sum(r[1] for r in rows)} (target 0), decoder underruns {sum(r[5] for r in rows)}")
print(f"work per refresh: median of trial medians {statistics.median(r[2] for r in rows):.2f} ms "
      f"(target < 2 ms), worst refresh {max(r[3] for r in rows):.2f} ms, "
      f"longest swap interval {max(r[4] for r in rows):.2f} ms (period {1000 / 90:.2f} ms)")
print(f"work on the refreshes that show a new movie frame: median of trial medians "
      f"{statistics.median(r[6] for r in rows):.2f} ms")
PY
# The references, in the same run, at the same priority and 90 Hz pacing, each for as long
# as the session took: a full-screen window on the same Xvfb that only clears and swaps,
# then a thread that only wakes. What they drop is the machine's, not the presenter's.
DISPLAY=$disp "$build/bench/pacing_bench" --swap "$session_s" 90 "${flag[@]}"
"$build/bench/pacing_bench" --wake "$session_s" 90 "${flag[@]}"
