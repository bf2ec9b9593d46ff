#!/usr/bin/env python3
"""Rating trials with sound (ITU-T P.910's ACR of clips that speak) through `facestudy
serve`, in headless chromium: movies with a tone per condition (A 440 Hz, B 660 Hz, made by
ffmpeg) imported with --transcode, a protocol whose [audio] plays the rated clip's sound,
and one participant who clicks sound on, sets the volume, and rates every clip by a click
on a point of the scale, one of them after playing it again.

usage: rating_sound_browser_test.py FACESTUDY

Checks: no sound starts before the participant's click; in the store every trial has its
rating and its frame_timing.audio_offset_ms within one refresh of 0 (the page's own
measure of the first play), the offsets the page measured; every rated clip's sound
started (one more for the clip played again). Prints the offsets. Exit 0 when all pass, 1
otherwise, 77 (skipped) without chromium or ffmpeg.
"""

import os
import shutil
import sqlite3
import statistics
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import cdp  # noqa: E402
import harness  # noqa: E402
import online_browser_test as online  # noqa: E402  (press_button)
import served_sound_test as served  # noqa: E402  (make_set, click, run_served)

check = harness.Checks()
PROTOCOL = """[study]
name = "ratedsound"
blocks = 1
seed = 3

[pairs]
from_manifest = true

[design]
kind = "acr"

[display]
refresh_hz = 60
movie_fps = 30

[timing]
policy = "paced-ok"

[audio]
play = "rated"

[instructions]
start = "Press any key."
"""
TRIALS = served.ITEMS * 2  # every item x condition once


def rate(page):
    """Every trial: its clip plays with its sound, then a point is clicked and submitted;
    the second trial is played again first. Returns how many were rated."""
    n = 0
    while True:
        page.wait_for("['rating', 'end', 'questionnaire', 'finishing', 'done'].includes(window.facestudy.phase)",
                      60)
        if page.eval("window.facestudy.phase") != "rating":
            return n
        if n == 1 and page.eval("!window.facestudy.playedAgain"):
            page.eval("window.facestudy.playedAgain = true")
            online.press_button(page, "Play again", False)
            page.wait_for("window.facestudy.phase === 'trial'")
            continue
        label = ("Good", "Fair", "Excellent")[n % 3]
        point = f"[...document.querySelectorAll('button.point')].find((b) => b.textContent.includes('{label}'))"
        page.wait_for(f"!!({point})")
        harness.tap(page, *harness.point_of(page, point), False)
        online.press_button(page, "Submit", False)
        n += 1
        page.wait_for(f"window.facestudy.acked >= {n}", 30)


def session(fs, set_dir, tmp):
    def steps(page):
        page.key("SPACE")
        page.wait_for("window.facestudy.phase === 'sound' && !!document.getElementById('unlock')")
        check(page.eval("window.facestudy.sound.starts.length") == 0, "no sound before the participant's click")
        served.click(page, "unlock")
        page.wait_for(f"{served.SCREEN}.startsWith('Set your')")
        served.click(page, "sound0")
        out = {"rated": rate(page)}
        served.finish_session(page)
        out["offsets"] = page.eval("window.facestudy.audioOffsets")
        out["starts"] = page.eval("window.facestudy.sound.starts")
        return out
    return served.run_served(fs, set_dir, tmp, PROTOCOL, "ear02", steps)


def examine(study, page):
    con = sqlite3.connect(f"file:{study}/study.sqlite?mode=ro", uri=True)
    rows = con.execute("SELECT f.trial, f.audio_offset_ms, s.measured_refresh_hz FROM frame_timing f "
                       "JOIN responses r ON r.participant = f.participant AND r.trial = f.trial "
                       "JOIN sessions s ON s.id = r.session ORDER BY f.trial").fetchall()
    ratings = con.execute("SELECT trial, value FROM ratings ORDER BY trial").fetchall()
    con.close()
    check(len(rows) == TRIALS == page["rated"] and len(ratings) == TRIALS,
          f"{len(rows)} trials and {len(ratings)} ratings stored, {page['rated']} rated ({TRIALS} planned)")
    offs = [r[1] for r in rows if r[1] is not None]
    check(len(offs) == len(rows), f"every rated clip's sound offset stored ({len(offs)} of {len(rows)})")
    if offs:
        period = 1000 / rows[0][2]
        print(f"figure: refresh {period:.2f} ms; the sound's start against the rated clip's frame 0 over "
              f"{len(offs)} trials: median {statistics.median(offs):.3f} ms, largest {max(offs, key=abs):.3f} ms")
        within = sum(1 for o in offs if abs(o) <= period)
        check(within == len(offs), f"{within} of {len(offs)} within one refresh ({period:.2f} ms) of frame 0")
        sent = [round(r["offset_ms"], 6) for r in page["offsets"]]
        check([round(o, 6) for o in offs] == sent, "the store keeps the offsets the page measured")
    # The volume screen's tone, every rated clip once, and the clip played again.
    check(len(page["starts"]) == 1 + TRIALS + 1, f"{len(page['starts'])} sounds started: the volume "
                                                 f"tone, {TRIALS} clips and the one played again")


def main():
    fs = os.path.abspath(sys.argv[1])
    if not cdp.find_chromium() or not shutil.which("ffmpeg"):
        print("skipped: chromium or ffmpeg not found")
        return 77
    tmp = tempfile.mkdtemp(prefix="facestudy-rated-sound-")
    try:
        page, study = session(fs, served.make_set(fs, tmp), tmp)
        check(page is not None, "the served session ran to its end")  # why not: the FAIL above
        if page:
            examine(study, page)
    except (subprocess.CalledProcessError, sqlite3.Error, OSError, KeyError) as e:
        check(False, f"{type(e).__name__}: {e}")
    return check.finish(tmp)


if __name__ == "__main__":
    sys.exit(main())
