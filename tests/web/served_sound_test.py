#!/usr/bin/env python3
"""The page's sound end to end through `facestudy serve`: movies with a tone per condition
(A 440 Hz, B 660 Hz, made by ffmpeg) imported with --transcode, a protocol whose [audio]
plays the left clip with Woods et al. (2017)'s headphone check, and one participant who
goes through the whole session in headless chromium over the DevTools protocol
(tests/web/cdp.py): the instructions, the sound screen's click, the volume screen, the
check through its buttons, 20 trials with 3 block breaks, the questionnaire.

usage: served_sound_test.py FACESTUDY

Checks: no AudioContext exists and no sound starts before the participant's first click,
and the one context is made inside that click; the check's six answers (5 right, known
from a seeded Math.random) reach the session's client record as 5 of 6, passed; in the
store every trial's frame_timing.audio_offset_ms is present and within one refresh of 0
(the page's own measure: 20 of 20), and sessions.audio names the page's "Web Audio"
context; the export's trials.csv carries the audio_offset_ms column. Prints the offsets
(median, largest). Exit 0 when all pass, 1 otherwise, 77 (skipped) without chromium or
ffmpeg.

cdp.py starts chromium with --autoplay-policy=no-user-gesture-required: the gesture rule
checked here is the page's own, not the browser's.
"""

import csv
import json
import os
import shutil
import signal
import sqlite3
import statistics
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import cdp  # noqa: E402
import serve_checks  # noqa: E402

ITEMS, BLOCKS = 5, 4  # 20 trials: one per item and block
failures = []

PROTOCOL = f"""[study]
name = "servedsound"
blocks = {BLOCKS}
seed = 7

[pairs]
from_manifest = true

[design]
pairs = [["A", "B"]]

[display]
refresh_hz = 60
movie_fps = 30

[timing]
policy = "paced-ok"

[audio]
play = "left"
headphone_check = "woods2017"

[instructions]
start = "Press any key."
"""

# Before the page's own scripts: every AudioContext made (and whether a user gesture was
# active then), and a seeded Math.random (the headphone check's only caller on the page),
# so that the test knows the check's answers.
PRELUDE = r"""
window.__made = [];
const RealContext = window.AudioContext;
window.AudioContext = class extends RealContext {
  constructor(o) { super(o); window.__made.push({ ms: performance.now(), active: navigator.userActivation.isActive }); }
};
window.__seeded = (seed) => () => ((seed = (seed * 1103515245 + 12345) % 2147483648) / 2147483648);
Math.random = window.__seeded(11);
"""


def check(ok, what):
    print(("ok   " if ok else "FAIL ") + what, flush=True)
    if not ok:
        failures.append(what)


def make_set(fs, tmp):
    """ITEMS items x conditions A (440 Hz) and B (660 Hz), 1.5 s at 30 fps, imported."""
    rows = ["item,condition,movie"]
    for i in range(ITEMS):
        for cond, hz in (("A", 440), ("B", 660)):
            path = os.path.join(tmp, f"item{i}_{cond}.mp4")
            subprocess.run(["ffmpeg", "-v", "error", "-f", "lavfi", "-i", "testsrc=s=160x120:r=30:d=1.5",
                            "-f", "lavfi", "-i", f"sine=f={hz}:sample_rate=48000:d=1.5",
                            "-c:v", "libx264", "-pix_fmt", "yuv420p", "-c:a", "aac", "-shortest",
                            "-y", path], check=True)
            rows.append(f"item{i},{cond},{path}")
    with open(os.path.join(tmp, "conditions.csv"), "w") as f:
        f.write("\n".join(rows) + "\n")
    subprocess.run([fs, "import", "--conditions", os.path.join(tmp, "conditions.csv"), "--transcode",
                    "--out", os.path.join(tmp, "set"), "--quiet"], check=True, stdout=subprocess.DEVNULL)
    return os.path.join(tmp, "set")


def click(page, element_id):
    """A real mouse click (press and release) at the middle of the element."""
    box = page.eval(f"(() => {{ const r = document.getElementById('{element_id}').getBoundingClientRect();"
                    " return [r.x + r.width / 2, r.y + r.height / 2]; })()")
    for kind in ("mousePressed", "mouseReleased"):
        page.send("Input.dispatchMouseEvent", {"type": kind, "x": box[0], "y": box[1], "button": "left",
                                               "clickCount": 1})


SCREEN = "document.getElementById('screen').textContent"


def sound_screens(page):
    """The sound's click, the volume screen, and the check: 5 answers right, the 4th wrong."""
    page.wait_for("window.facestudy.phase === 'sound' && !!document.getElementById('unlock')")
    page.eval("new Promise((r) => setTimeout(r, 300))")
    check(page.eval("window.__made.length") == 0 and page.eval("window.facestudy.sound.context === null")
          and page.eval("window.facestudy.sound.starts.length") == 0,
          "no AudioContext and no sound before the participant's first click")
    # The answers the page's check will draw: the same seeded stream, from its start.
    answers = page.eval("import('/static/headphone_check.js').then((m) => "
                        "m.woodsTrials(window.__seeded(11)).map((t) => t.answer))")
    click(page, "unlock")
    page.wait_for(f"{SCREEN}.startsWith('Set your')")
    made = page.eval("window.__made")
    check(len(made) == 1 and made[0]["active"], f"one AudioContext, made inside the click ({made})")
    click(page, "sound0")
    page.wait_for(f"{SCREEN}.startsWith('Put on')")
    click(page, "sound0")
    for i, a in enumerate(answers):
        page.wait_for(f"{SCREEN}.startsWith('Which')", timeout=30)
        click(page, "sound%d" % (a if i != 3 else (a + 1) % 3))
        page.wait_for(f"!{SCREEN}.startsWith('Which')", timeout=10)
    return page.wait_for("window.facestudy.headphone", timeout=10)


def trials(page):
    """Presses LEFT in each trial once it has drawn 10 refreshes; the block breaks' SPACE."""
    done = 0
    while True:
        page.wait_for("['trial', 'break', 'end', 'questionnaire', 'done'].includes(window.facestudy.phase)", 60)
        p = page.eval("window.facestudy.phase")
        if p == "break":
            page.key("SPACE")
            page.wait_for("window.facestudy.phase !== 'break'")
            continue
        if p != "trial":
            return done
        page.eval("window.facestudy.drawnAtStart = window.facestudy.stats.drawn")
        page.wait_for("window.facestudy.phase === 'trial' && "
                      "window.facestudy.stats.drawn > window.facestudy.drawnAtStart + 10", 60)
        page.key("LEFT")
        done += 1
        page.wait_for(f"window.facestudy.acked >= {done}", 60)


def run_served(fs, set_dir, tmp, protocol, participant, steps):
    """`facestudy serve` of `protocol` (TOML text) over `set_dir`, one chromium page with
    PRELUDE at `participant`'s link, and steps(page) for what the participant does (a dict
    of what the page kept, or a CdpError). Returns (that dict or None, the study folder)."""
    proto = os.path.join(tmp, "study.toml")
    with open(proto, "w") as f:
        f.write(protocol)
    study, port = os.path.join(tmp, "study"), serve_checks.free_port()
    log = open(os.path.join(tmp, "serve.log"), "wb")
    server = subprocess.Popen([fs, "serve", "--protocol", proto, "--stimuli", set_dir, "--study", study,
                               "--port", str(port)], stdout=subprocess.PIPE, stderr=log)
    line = server.stdout.readline().decode()
    if not line.startswith("serving"):
        server.kill()
        check(False, "serve started: " + line.strip())
        return None, study
    b = cdp.Browser()
    page = b.new_page()
    try:
        page.send("Page.addScriptToEvaluateOnNewDocument", {"source": PRELUDE})
        page.goto(f"http://127.0.0.1:{port}/?participant={participant}")
        page.wait_for("window.facestudy && window.facestudy.phase === 'instructions'")
        out = steps(page)
    except cdp.CdpError as e:
        check(False, f"the session in the browser: {e} (phase "
                     f"{page.eval('window.facestudy && window.facestudy.phase')}, error "
                     f"{page.eval('window.facestudy && window.facestudy.error')})")
        out = None
    finally:
        page.close()
        b.close()
        server.send_signal(signal.SIGTERM)
        server.wait(timeout=20)
        log.close()
    return out, study


def finish_session(page):
    """The end screen, the questionnaire left as it is, the completion code."""
    if page.eval("window.facestudy.phase") == "end":
        page.key("SPACE")
    page.wait_for("window.facestudy.phase === 'questionnaire' || window.facestudy.phase === 'done'")
    if page.eval("!!document.getElementById('submit')"):
        click(page, "submit")  # the protocol's default questionnaire, its fields left as they are
    return page.wait_for("window.facestudy.phase === 'done' && window.facestudy.completionCode", 20)


def session(fs, set_dir, tmp):
    """One participant through the whole served session; returns what the page kept."""
    def steps(page):
        out = {}
        page.key("SPACE")
        out["headphone"] = sound_screens(page)
        out["trials"] = trials(page)
        out["code"] = finish_session(page)
        out["offsets"] = page.eval("window.facestudy.audioOffsets")
        out["starts"] = page.eval("window.facestudy.sound.starts")
        out["unlocked"] = page.eval("window.facestudy.sound.unlockedAtMs")
        return out
    return run_served(fs, set_dir, tmp, PROTOCOL, "ear01", steps)


def examine_store(fs, study, tmp, page):
    """The store and the export against what the page `page` kept (session()'s dict)."""
    con = sqlite3.connect(f"file:{study}/study.sqlite?mode=ro", uri=True)
    rows = con.execute("SELECT f.trial, f.audio_offset_ms, s.measured_refresh_hz FROM frame_timing f "
                       "JOIN responses r ON r.participant = f.participant AND r.trial = f.trial "
                       "JOIN sessions s ON s.id = r.session ORDER BY f.trial").fetchall()
    sessions = con.execute("SELECT audio, client FROM sessions").fetchall()
    con.close()
    n = ITEMS * BLOCKS
    check(len(rows) == n == page["trials"], f"{len(rows)} trials stored, {page['trials']} played ({n} planned)")
    offs = [r[1] for r in rows if r[1] is not None]
    check(len(offs) == len(rows), f"every trial stored its sound offset ({len(offs)} of {len(rows)})")
    if offs and rows:
        period = 1000 / rows[0][2]
        within = sum(1 for o in offs if abs(o) <= period)
        largest = max(offs, key=abs)
        print(f"figure: refresh {period:.2f} ms; the page's measure of the sound's start against frame 0 "
              f"over {len(offs)} served trials: median {statistics.median(offs):.3f} ms, largest "
              f"{largest:.3f} ms, mean |x| {statistics.mean(abs(o) for o in offs):.3f} ms")
        check(within == len(rows) == n, f"{within} of {len(rows)} trials start the sound within one refresh "
                                        f"({period:.2f} ms) of frame 0")
        late = sum(1 for r in page["offsets"] if r.get("late"))
        check(late == 0, f"{late} of {len(page['offsets'])} trials asked for a start that had already passed")
        stored = [round(o, 6) for o in offs]
        sent = [round(r["offset_ms"], 6) for r in page["offsets"]]
        check(stored == sent, "the store keeps the offsets the page measured, trial by trial")
    check(len(sessions) == 1, f"one session stored ({len(sessions)})")
    if sessions:
        audio = json.loads(sessions[0][0] or "{}")
        client = json.loads(sessions[0][1] or "{}")
        check(audio.get("output") == "Web Audio" and audio.get("audioSampleRate", 0) > 0,
              f"sessions.audio names the page's Web Audio context ({sessions[0][0]})")
        check((client.get("headphoneCheck"), client.get("headphoneCorrect"), client.get("headphoneTrials"),
               client.get("headphonePassed")) == ("woods2017", 5, 6, True),
              f"the headphone check through its screens: 5 of 6 right, passed, in the session's record "
              f"(page {page['headphone']})")
    check(len(page["starts"]) == 1 + 6 + n and min(page["starts"]) > page["unlocked"],
          f"{len(page['starts'])} sounds started, every one after the click: the volume tone, 6 checks, "
          f"{n} trials")
    out = os.path.join(tmp, "export")
    r = subprocess.run([fs, "export", "--study", study, "--out", out], capture_output=True, text=True)
    table = os.path.join(out, "derivatives", "facestudy", "trials.csv")
    exported = list(csv.DictReader(open(table))) if r.returncode == 0 and os.path.exists(table) else []
    check(len(exported) == n and all(row.get("audio_offset_ms") not in (None, "") for row in exported),
          f"the export's trials.csv: {len(exported)} rows, each with its audio_offset_ms"
          + ("" if r.returncode == 0 else ": " + r.stderr.strip()))


def main():
    fs = os.path.abspath(sys.argv[1])
    if not cdp.find_chromium() or not shutil.which("ffmpeg"):
        print("skipped: chromium or ffmpeg not found")
        return 77
    tmp = tempfile.mkdtemp(prefix="facestudy-served-sound-")
    try:
        set_dir = make_set(fs, tmp)
        page, study = session(fs, set_dir, tmp)
        if page:
            check(len(page["code"]) > 0, f"the session ends with a completion code ({page['code']})")
            examine_store(fs, study, tmp, page)
    except (subprocess.CalledProcessError, sqlite3.Error, OSError, KeyError) as e:
        check(False, f"{type(e).__name__}: {e}")
    print("all passed" if not failures else f"{len(failures)} failed")
    if not failures:
        shutil.rmtree(tmp, ignore_errors=True)
    else:
        print("kept: " + tmp)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
