# The presenter in a real window under Xvfb, with key presses injected through the X
# server (XTEST): a part of cli_test.sh, sourced by it (its helpers, $fs, $tmp and the
# stimulus set it made are in scope).
# --- the presenter in a real window under Xvfb, key presses injected through the X server (XTEST)
if command -v Xvfb >/dev/null && command -v xdotool >/dev/null && [ -f "$tmp/set/manifest.json" ]; then
  disp=""
  for n in $(seq 90 99); do [ -e "/tmp/.X$n-lock" ] || { disp=":$n"; break; }; done
  [ -n "$disp" ] || disp=":$(( 90 + RANDOM % 9 ))"
  Xvfb "$disp" -screen 0 1280x1024x24 >/dev/null 2>&1 &
  xvfb=$!
  sleep 1.5
  cat >"$tmp/window.toml" <<'TOML'
[study]
name = "window"
blocks = 2
seed = 3

[pairs]
expressions = ["happy", "agreement_yes"]

[display]
refresh_hz = 60
movie_fps = 30
pair_width_deg = 17.0       # 239 mm at 80 cm: 765 px on a 1280 px, 400 mm wide monitor
viewing_distance_cm = 80.0
monitor_width_mm = 400.0
photodiode = true           # the patch in the top-left corner (docs/timing.md)

[instructions]
start = "Which face moves more naturally? Press any key."
block_break = "Break. Press any key."
end = "Done. Press any key."

[[questionnaire]]
id = "gender"
prompt = "Gender"
options = ["female", "male", "other"]

[[questionnaire]]
id = "age"
prompt = "Age"
type = "number"
TOML
  DISPLAY=$disp "$fs" run --protocol "$tmp/window.toml" --stimuli "$tmp/set" --participant W1 --study "$tmp/win" >"$tmp/win.txt" 2>&1 &
  runpid=$!
  wid=$(DISPLAY=$disp timeout 20 xdotool search --sync --name facestudy | head -1)
  keys=""
  if [ -n "$wid" ]; then
    DISPLAY=$disp xdotool windowfocus --sync "$wid"
    # start, 2 trials, block break, 2 trials, end, gender = male, age = 31
    for k in space Left Right space Right Left space 2; do
      sleep 1.2
      DISPLAY=$disp xdotool key "$k"
      keys="$keys $k"
      # During the first trial, the screen as the X server has it, 8 times at 30 Hz: with a
      # kept back buffer two of every three refreshes are swapped without drawing.
      if [ "$keys" = " space" ] && command -v ffmpeg >/dev/null; then
        sleep 0.2
        eval "$(DISPLAY=$disp xdotool getwindowgeometry --shell "$wid")"  # X Y WIDTH HEIGHT
        grab_size="${WIDTH}x${HEIGHT}"
        # 45 grabs a second: not a multiple of the 30 fps movie, so the patch's two states
        # both come up.
        ffmpeg -loglevel error -f x11grab -framerate 45 -video_size "$grab_size" -i "$disp+$X,$Y" \
          -frames:v 8 -pix_fmt gray -f rawvideo "$tmp/grab.raw" 2>"$tmp/grab.err" || true
      fi
    done
    sleep 0.8
    DISPLAY=$disp xdotool type 31
    DISPLAY=$disp xdotool key Return
  fi
  wait $runpid
  python3 - "$tmp/win/study.sqlite" <<'PY' && ok "presenter under Xvfb: $(tail -1 "$tmp/win.txt")" || bad "presenter under Xvfb: $(cat "$tmp/win.txt")"
import sqlite3, sys
db = sqlite3.connect(sys.argv[1])
rows = db.execute("SELECT p.trial, p.a_left, r.response_left, r.chose_a, r.rt_s FROM planned_trials p JOIN responses r "
                  "ON r.participant = p.participant AND r.trial = p.trial WHERE p.participant = 'W1' ORDER BY p.trial").fetchall()
assert [r[2] for r in rows] == [1, 0, 0, 1], rows          # Left, Right, Right, Left as pressed
assert all(r[3] == (r[1] == r[2]) for r in rows), rows     # chose_a follows the side of A
assert all(0 < r[4] < 10 for r in rows), rows
answers = dict(db.execute("SELECT item, value FROM answers WHERE participant = 'W1'").fetchall())
assert answers == {"gender": "male", "age": "31"}, answers
mode, source, deg = db.execute("SELECT timing_mode, timestamp_source, pair_width_deg FROM sessions").fetchone()
assert mode == "paced", mode                                  # Xvfb has no vsync
assert source == "glFinish + steady clock", source            # Xvfb's GLX has no OML
assert abs(deg - 17.0) < 0.05, deg                            # degrees of visual angle, whole pixels
machine = db.execute("SELECT machine FROM sessions").fetchone()[0]
assert "cores)" in machine, machine                           # host, kernel, cores
for shown, dropped, work, longest, underruns in db.execute(
        "SELECT refreshes_shown, refreshes_dropped, work_ms_median, work_ms_max, decoder_underruns FROM frame_timing"):
    assert shown > 30 and 0 < work <= longest and underruns >= 0, (shown, work, longest)

assert db.execute("SELECT finished FROM participants WHERE id = 'W1'").fetchone()[0] == 1
back = db.execute("SELECT back_buffer FROM sessions").fetchone()[0]
assert back == "kept", back                                   # Mesa's software GLX swaps by copying
for (new_frame,) in db.execute("SELECT work_ms_median_new_frame FROM frame_timing"):
    assert new_frame > 0, new_frame
PY
  if [ -s "$tmp/grab.raw" ]; then
    python3 - "$tmp/grab.raw" "$grab_size" <<'PY' 2>"$tmp/grab.py.err" && ok "every screen grabbed in a trial shows both clips (held refreshes are not drawn), the photodiode patch toggling with the movie frames ($(tail -1 "$tmp/grab.py.err"))" || bad "screen grabs: $(tail -1 "$tmp/grab.py.err") $(cat "$tmp/grab.err")"
import sys
W, H = map(int, sys.argv[2].split("x"))
raw = open(sys.argv[1], "rb").read()
frames = [raw[i * W * H:(i + 1) * W * H] for i in range(len(raw) // (W * H))]
assert len(frames) == 8, len(frames)
def spread(f, x0, x1, y0, y1):  # grey levels in a box, every 4th pixel
    v = [f[y * W + x] for y in range(y0, y1, 4) for x in range(x0, x1, 4)]
    return max(v) - min(v)
for i, f in enumerate(frames):
    # The pair (765 x 510 px, centred in the window) has a face in each half; above and
    # below it, the uniform background.
    cx, cy = W // 2, H // 2
    s = (spread(f, cx - 350, cx - 30, cy - 200, cy + 200), spread(f, cx + 30, cx + 350, cy - 200, cy + 200),
         spread(f, 64, W, 0, cy - 262), spread(f, 0, W, cy + 262, H))
    assert s[0] > 40 and s[1] > 40 and s[2] <= 2 and s[3] <= 2, (i, s)
# The photodiode patch (48 px, top-left): all white or all black in every grab, and it
# changes between two grabs exactly when the left clip's picture does (a new movie frame).
patch = []
for f in frames:
    v = [f[y * W + x] for y in range(4, 44, 4) for x in range(4, 44, 4)]
    assert max(v) - min(v) <= 2 and (min(v) >= 250 or max(v) <= 5), v
    patch.append(v[0] >= 250)
cx, cy = W // 2, H // 2
for i in range(1, len(frames)):
    clip_changed = frames[i][(cy - 250) * W:(cy + 250) * W] != frames[i - 1][(cy - 250) * W:(cy + 250) * W]
    assert (patch[i] != patch[i - 1]) <= clip_changed, (i, patch)
assert True in patch and False in patch, patch
print("photodiode states:", "".join("W" if p else "B" for p in patch), file=sys.stderr)
PY
  else
    echo "skip: ffmpeg's x11grab gave no screen grabs ($(cat "$tmp/grab.err" 2>/dev/null)); screen content not checked"
  fi
  DISPLAY=$disp "$fs" run --protocol "$tmp/window.toml" --stimuli "$tmp/set" --participant W1 --study "$tmp/win" >/dev/null 2>"$tmp/again.err"
  [ $? -eq 2 ] && grep -q "already finished" "$tmp/again.err" && ok "a finished participant is refused: $(cat "$tmp/again.err")" || bad "finished participant not refused"
  DISPLAY=$disp "$fs" run --protocol "$tmp/window.toml" --stimuli "$tmp/set" --participant W2 --study "$tmp/win" --strict >/dev/null 2>"$tmp/strict.err"
  [ $? -eq 2 ] && grep -q "strict" "$tmp/strict.err" && ok "--strict refuses paced timing" || bad "--strict: $(cat "$tmp/strict.err")"
  # The protocol's [timing] policy = "vsync" is honoured without --strict, and the refused
  # session stores nothing; --timing-policy paced-ok is the way past it.
  sed 's/^\[display\]/[timing]\npolicy = "vsync"\n\n[display]/' "$tmp/window.toml" >"$tmp/vsync.toml"
  DISPLAY=$disp "$fs" run --protocol "$tmp/vsync.toml" --stimuli "$tmp/set" --participant W4 --study "$tmp/win" >/dev/null 2>"$tmp/policy.err"
  [ $? -eq 2 ] && grep -q 'timing policy is "vsync"' "$tmp/policy.err" && [ "$(wc -l <"$tmp/policy.err")" -eq 1 ] &&
    python3 -c "import sqlite3,sys; sys.exit(sqlite3.connect('$tmp/win/study.sqlite').execute(\"SELECT COUNT(*) FROM participants WHERE id = 'W4'\").fetchone()[0])" &&
    ok "policy = \"vsync\" without vsync: refused, nothing stored" || bad "policy vsync: $(cat "$tmp/policy.err")"
  DISPLAY=$disp "$fs" run --protocol "$tmp/window.toml" --stimuli "$tmp/set" --participant W3 --study "$tmp/win" --monitor 7 >/dev/null 2>"$tmp/monitor.err"
  [ $? -eq 2 ] && grep -q "monitor 7 does not exist" "$tmp/monitor.err" && [ "$(wc -l <"$tmp/monitor.err")" -eq 1 ] &&
    python3 -c "import sqlite3,sys; sys.exit(sqlite3.connect('$tmp/win/study.sqlite').execute(\"SELECT COUNT(*) FROM participants WHERE id = 'W3'\").fetchone()[0])" &&
    ok "a monitor that does not exist: $(cat "$tmp/monitor.err"), nothing stored" || bad "--monitor 7: $(cat "$tmp/monitor.err")"
  # The same into a new study folder: the failed run leaves no folder behind.
  DISPLAY=$disp "$fs" run --protocol "$tmp/window.toml" --stimuli "$tmp/set" --participant W3 --study "$tmp/never" --monitor 7 >/dev/null 2>"$tmp/monitor2.err"
  [ $? -eq 2 ] && [ ! -e "$tmp/never" ] && ok "a run that fails before its first trial leaves no new study folder" ||
    bad "failed run left $(ls -A "$tmp/never" 2>&1 | tr '\n' ' ')"
  # kill -9 during sessions in the real window, then --resume until the participant is
  # done: every planned trial answered once, none lost, none twice, the database intact.
  kills=0
  for delay in 1.5 2.5 3.5; do
    DISPLAY=$disp "$fs" run --protocol "$tmp/window.toml" --stimuli "$tmp/set" --participant K1 --study "$tmp/killrun" --simulated --resume >/dev/null 2>&1 &
    pid=$!
    sleep $delay
    kill -9 $pid 2>/dev/null
    wait $pid 2>/dev/null
    [ $? -eq 137 ] && kills=$((kills + 1))  # killed, not already finished
  done
  DISPLAY=$disp "$fs" run --protocol "$tmp/window.toml" --stimuli "$tmp/set" --participant K1 --study "$tmp/killrun" --simulated --resume >/dev/null 2>"$tmp/killrun.err"
  rc=$?
  if [ "$kills" -ge 1 ] && { [ $rc -eq 0 ] || grep -q "already finished" "$tmp/killrun.err"; } && python3 - "$tmp/killrun/study.sqlite" <<'PY'
import sqlite3, sys
db = sqlite3.connect(sys.argv[1])
assert db.execute("PRAGMA integrity_check").fetchone()[0] == "ok"
planned = db.execute("SELECT COUNT(*) FROM planned_trials WHERE participant = 'K1'").fetchone()[0]
answered = db.execute("SELECT COUNT(*), COUNT(DISTINCT trial) FROM responses WHERE participant = 'K1'").fetchone()
assert planned >= 4 and answered[0] == answered[1] == planned, (planned, answered)
assert db.execute("SELECT finished FROM participants WHERE id = 'K1'").fetchone()[0] == 1
PY
  then
    ok "kill -9 of the window session ($kills kills) then --resume: every planned trial answered once, database intact"
  else
    bad "kill -9 of run: $kills kills, rc $rc, $(cat "$tmp/killrun.err")"
  fi
  # Several questions per trial: a simulated participant in the window answers each in
  # turn; the first question's answer goes into responses, the second's into
  # question_responses, one row per answered trial.
  cat >"$tmp/questions.toml" <<'TOML'
[study]
name = "questions"
blocks = 2
seed = 5

[design]
kind = "pairs"

[[design.question]]
id = "natural"
prompt = "Which face moves more naturally?"

[[design.question]]
id = "lipsync"
prompt = "Which has better lip sync?"

[display]
refresh_hz = 60
movie_fps = 30
TOML
  if DISPLAY=$disp timeout 120 "$fs" simulate --protocol "$tmp/questions.toml" --stimuli "$tmp/set" --study "$tmp/questions" \
       --participants 1 --visual >"$tmp/questions.txt" 2>&1 && python3 - "$tmp/questions/study.sqlite" <<'PY'
import sqlite3, sys
db = sqlite3.connect(sys.argv[1])
assert db.execute("SELECT version FROM schema_version").fetchone()[0] >= 8  # with question_responses
responses = db.execute("SELECT r.participant, r.trial, p.a_left FROM responses r JOIN planned_trials p "
                       "ON p.participant = r.participant AND p.trial = r.trial ORDER BY r.trial").fetchall()
assert len(responses) >= 4, responses                     # 2 items x 2 blocks, repeats included
further = db.execute("SELECT participant, trial, question, response_left, chose_a, rt_s FROM question_responses "
                     "ORDER BY trial").fetchall()
assert [(f[0], f[1]) for f in further] == [(r[0], r[1]) for r in responses], (further, responses)
assert all(f[2] == "lipsync" for f in further), further   # the first question stays in responses
sides = {(r[0], r[1]): r[2] for r in responses}
assert all(f[4] == (f[3] == sides[(f[0], f[1])]) for f in further), further  # chose_a follows the side of A
assert all(0 < f[5] < 10 for f in further), further
assert db.execute("SELECT finished FROM participants").fetchone()[0] == 1
PY
  then
    ok "two questions per trial in the window: one answer per trial to the second in question_responses"
  else
    bad "two questions per trial in the window: $(tail -3 "$tmp/questions.txt")"
  fi
  kill $xvfb 2>/dev/null
else
  echo "skip: Xvfb or xdotool missing; presenter not tested"
fi
