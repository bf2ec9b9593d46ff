# The built-in takes' gaze (sourced by cli_test.sh in its stimulus block: $fs, $tmp, $A and
# the helpers): the ground truth holds each complex take's gaze in the head, and
# `--eyes tracked` with that ground truth moves the eyes by it, in the eyes only; the
# paper's set (auto) keeps none.
python3 - "$A/ground_truth.json" <<'PY' >"$tmp/gt_gaze.txt" 2>&1 &&
import json, sys
gt = json.load(open(sys.argv[1]))
complex_ = [r for r in gt["recordings"] if r["kind"] == "complex"]
assert len(complex_) == 12 and all(len(r["gaze_in_head_deg"]) == r["frames"] for r in complex_)
assert all("gaze_in_head_deg" not in r for r in gt["recordings"] if r["kind"] == "single_au")
happy = next(r for r in complex_ if r["file"].endswith("happy.c3d"))["gaze_in_head_deg"]
fast = sum(1 for a, b in zip(happy, happy[1:]) if abs(b[0] - a[0]) * 120 > 30)
print("12 complex takes with gaze in the ground truth; happy: %d frames, %d in saccades" % (len(happy), fast))
PY
  ok "$(cat "$tmp/gt_gaze.txt")" || bad "ground truth gaze: $(tail -2 "$tmp/gt_gaze.txt")"
mkdir -p "$tmp/one"
cp "$A/mocap/takes/happy.c3d" "$tmp/one/"
# Every sub-frame drawn: as the motion needs would blur the moving mouth by the eyes'
# saccades too, where the frame's largest motion is theirs.
one=(--basis "$A/mocap/basis" --takes "$tmp/one" --model "$A/scan" --ground-truth "$A/ground_truth.json" --quiet
  --every-subframe)
if "$fs" stimuli "${one[@]}" --eyes tracked --out "$tmp/one_tracked" >/dev/null 2>&1 &&
  "$fs" stimuli "${one[@]}" --eyes static --out "$tmp/one_static" >/dev/null 2>&1 &&
  "$fs" stimuli "${one[@]}" --out "$tmp/one_auto" >/dev/null 2>&1; then
  python3 - "$tmp" "$(dirname "${BASH_SOURCE[0]}")/../tools" <<'PY' >"$tmp/gaze_one.txt" 2>&1 &&
import json, sys
t = sys.argv[1]
sys.path.insert(0, sys.argv[2])
from movie_frames import frames
assert json.load(open(t + "/one_tracked/manifest.json"))["eyes"] == "tracked"
assert json.load(open(t + "/one_auto/manifest.json"))["eyes"] == "none"  # the paper's
W, H = 480, 640
a, b = frames(t + "/one_tracked/happy_A.mp4"), frames(t + "/one_static/happy_A.mp4")
# Rows with 3 or more pixels changed: a lone pixel elsewhere is the encoder's, whose bits
# the moving eyes shift.
from collections import Counter
rows, differing = set(), 0
for x, y in zip(a, b):
    per_row = Counter(i // W for i, (p, q) in enumerate(zip(x, y)) if abs(p - q) > 40)
    differing += bool(per_row)
    rows |= {r for r, n in per_row.items() if n >= 3}
assert sum(abs(p - q) for p, q in zip(a[0], b[0])) / (W * H) < 0.3, "frame 0 looks at the camera"
assert differing > len(a) // 3, (differing, len(a))
assert max(rows) - min(rows) < H * 0.15, (min(rows), max(rows))
print("%d of %d frames with the eyes moved, all in rows %d-%d" % (differing, len(a), min(rows), max(rows)))
PY
  ok "stimuli --eyes tracked on a built-in take: its ground-truth gaze ($(cat "$tmp/gaze_one.txt"))" ||
    bad "built-in gaze: $(tail -3 "$tmp/gaze_one.txt")"
else
  bad "stimuli --eyes tracked on a built-in take"
fi
