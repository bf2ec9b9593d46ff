# Sourced by cli_test.sh (its helpers ok, bad, expect_bad_input and $fs, $tmp, $tools):
# blendshape captures in each layout scripts/capture_samples.py writes, through inspect,
# convert, solve and stimuli, and their bad input.
root=$(cd "$tools/../.." && pwd)
if python3 "$root/scripts/capture_samples.py" "$tmp/cap" >/dev/null; then
  "$fs" inspect "$tmp/cap/openface.csv" --json | python3 -c 'import json,sys; d=json.load(sys.stdin); sys.exit(0 if d["capture_format"]=="openface" and d["frames"]==90 and d["gaps"]["frames"]==7 and d["head_translation"] and d["gaze"]=="camera" and "AU13" in d["aus_missing"] else 1)' &&
    ok "inspect an OpenFace capture: format, frames, gaps, head, gaze, AUs missing" || bad "inspect OpenFace capture"
  "$fs" inspect "$tmp/cap/live_link_face.csv" | grep -q "rate       60 Hz" && ok "inspect a Live Link Face capture" || bad "inspect Live Link Face"
  "$fs" convert "$tmp/cap/live_link_face.csv" "$tmp/llf.csv" >/dev/null 2>&1 &&
    head -1 "$tmp/llf.csv" | grep -q "^frame,time_s,AU01L,AU01R," && [ "$(wc -l <"$tmp/llf.csv")" -eq 181 ] &&
    head -1 "$tmp/llf_head_pose.csv" | grep -q "^frame,time_s,qw,qx,qy,qz" &&
    ok "convert a Live Link Face capture to weights and head pose CSV" || bad "convert Live Link Face"
  "$fs" convert "$tmp/cap/mediapipe.csv" "$tmp/mp.csv" --mirror >/dev/null 2>&1 && ok "convert --mirror" || bad "convert --mirror"
  "$fs" solve --take "$tmp/cap/openface.csv" --technique B --out "$tmp/of_B.csv" >/dev/null 2>&1 &&
    head -1 "$tmp/of_B.csv" | grep -q "^frame,time_s,peak,AU45,residual_mm" && [ -f "$tmp/of_B_head_pose.csv" ] &&
    "$fs" solve --take "$tmp/cap/live_link_face.csv" --aus AU12,AU45 --out "$tmp/llf_A.csv" >/dev/null 2>&1 &&
    head -1 "$tmp/llf_A.csv" | grep -q "^frame,time_s,AU12,AU45,residual_mm" &&
    ok "solve a capture: technique B's peak and blink, technique A on --aus" || bad "solve a capture"
  if [ -d "$tmp/actors" ]; then
    mkdir -p "$tmp/captakes" && cp "$tmp/cap/live_link_face.csv" "$tmp/cap/openface.csv" "$tmp/captakes/"
    "$fs" stimuli --basis "$tmp/actors/mocap/basis" --takes "$tmp/captakes" --model "$tmp/actors/scan" \
      --out "$tmp/capset" --quiet >/dev/null 2>&1 &&
      python3 -c 'import json,sys; e={x["name"]: x for x in json.load(open(sys.argv[1]))["expressions"]}; sys.exit(0 if e["live_link_face"]["frames"]==90 and e["openface"]["peak_frame_120hz"]==45 and "residual_mm_rms" not in e["openface"] else 1)' "$tmp/capset/manifest.json" &&
      [ -s "$tmp/capset/live_link_face_A.mp4" ] && [ -s "$tmp/capset/openface_B.mp4" ] &&
      ok "stimuli --takes of captures: both techniques' movies, 60 fps Live Link Face at 30 fps" ||
      bad "stimuli --takes of captures"
    # The eyes follow the capture's gaze (auto: the takes have gaze, the face eyeballs):
    # against the same set with static eyes, the frames before the gaze step (at 60 %) are
    # the same and those after differ, in the eyes only.
    "$fs" stimuli --basis "$tmp/actors/mocap/basis" --takes "$tmp/captakes" --model "$tmp/actors/scan" \
      --eyes static --out "$tmp/capset_static" --quiet >/dev/null 2>&1 &&
      python3 - "$tmp/capset" "$tmp/capset_static" "$tools" <<'PY' >"$tmp/gaze.txt" 2>&1 &&
import json, sys
tracked, static = sys.argv[1], sys.argv[2]
sys.path.insert(0, sys.argv[3])
from movie_frames import frames
assert json.load(open(tracked + "/manifest.json"))["eyes"] == "tracked"
assert json.load(open(static + "/manifest.json"))["eyes"] == "static"
W, H = 480, 640
a, b = frames(tracked + "/live_link_face_A.mp4"), frames(static + "/live_link_face_A.mp4")
assert len(a) == len(b) == 90, (len(a), len(b))
def diff(x, y):
    d = [abs(p - q) for p, q in zip(x, y)]
    changed = [i for i, v in enumerate(d) if v > 40]
    per_row = {}
    for i in changed:
        per_row[i // W] = per_row.get(i // W, 0) + 1
    rows = sorted(r for r, n in per_row.items() if n >= 3)  # a lone pixel is the encoder's
    return sum(d) / len(d), len(changed), (rows[0], rows[-1]) if rows else None
before, after = diff(a[40], b[40]), diff(a[80], b[80])
assert before[0] < 0.3 and before[1] < 20, before
assert after[1] > 100, after
lo, hi = after[2]
assert hi - lo < H * 0.15, after  # one band of rows: the eyes
# The blink (centred at 0.9 s: frame 27) still closes the lids over the moving eyes: the
# sclera's grey pixels in the eyes' box all but vanish.
def grey(f):
    return sum(1 for y in range(215, 265) for x in range(140, 340)
               if max(f[(y * W + x) * 3:(y * W + x) * 3 + 3]) - min(f[(y * W + x) * 3:(y * W + x) * 3 + 3]) < 15
               and 45 < max(f[(y * W + x) * 3:(y * W + x) * 3 + 3]) < 220)
rgb = frames(tracked + "/live_link_face_A.mp4", "rgb24")
open_eyes, closed = grey(rgb[10]), grey(rgb[27])
assert closed < 0.1 * open_eyes, (open_eyes, closed)
print("gaze: frame 40 mean |d| %.3f, frame 80 %d pixels changed in rows %d-%d; sclera pixels %d open, %d in the blink"
      % (before[0], after[1], lo, hi, open_eyes, closed))
PY
      ok "stimuli: tracked eyes follow the capture's gaze ($(cat "$tmp/gaze.txt"))" ||
      bad "tracked eyes: $(tail -3 "$tmp/gaze.txt")"
  fi
fi
printf 'a,b\n1,2\n3,4\n' >"$tmp/nocap.csv"
expect_bad_input "capture header of no format" "$tmp/nocap_w" "nocap.csv:1: the header matches no capture format" -- "$fs" convert "$tmp/nocap.csv" "$tmp/nocap_w.csv"
printf 'time_s,jawOpen\n0,0.1\n0.2,0.1\n0.1,0.2\n' >"$tmp/back.csv"
expect_bad_input "capture time going back" "$tmp/back_w" "back.csv:4: time goes back" -- "$fs" convert "$tmp/back.csv" "$tmp/back_w.csv"
printf 'frame, timestamp, confidence, success, AU12_r\n1, 0, 0.9, 0, 1\n2, 0.033, 0.9, 0, 1\n' >"$tmp/nosuccess.csv"
expect_bad_input "OpenFace without a successful frame" "" "nosuccess.csv:3: no frame with success = 1" -- "$fs" inspect "$tmp/nosuccess.csv"
