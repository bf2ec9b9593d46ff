#!/usr/bin/env python3
"""Rating trials (ITU-T P.910's ACR, and a slider) through `facestudy serve`, in headless
chromium: robots rate every clip by mouse and by touch, one asks to see a clip again; the
ratings reach the store with their times, plays and share watched; `export` writes them as
ratings.csv and `analyze --study` gives their mean opinion scores and subject model; a DCR
study shows each clip after its reference and rates it on P.910's impairment scale by keys.

usage: rating_browser_test.py FACESTUDY

Exit 0 when all pass, 1 otherwise; 77 when chromium or ffmpeg is absent.
"""

import json
import os
import shutil
import sqlite3
import subprocess
import sys
import tempfile
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import cdp  # noqa: E402
import harness  # noqa: E402
import online_browser_test as online  # noqa: E402  (press_button)
import serve_checks  # noqa: E402

check = harness.Checks()
PROTOCOL = """[study]
name = "mos"
blocks = 1
seed = 2

[pairs]
from_manifest = true

[design]
kind = "acr"

[[design.question]]
id = "quality"
prompt = "How good is this clip?"

[[design.question]]
id = "realism"
prompt = "How real does it look?"
scale = "slider"
labels = ["not at all", "completely"]

[display]
refresh_hz = 60
movie_fps = 30

[timing]
policy = "paced-ok"
"""
DCR = PROTOCOL.split("[design]")[0].replace('name = "mos"', 'name = "dcr"') + """[design]
kind = "dcr"
reference = "ours"

[display]
refresh_hz = 60
movie_fps = 30
"""



def make_set(fs, tmp):
    rows = []
    for item, hue in (("talk", 0), ("sing", 60)):
        for cond, noise in (("ours", 0), ("base", 40)):
            name = f"{item}_{cond}.mp4"
            harness.ffmpeg_clip(os.path.join(tmp, name), "160x120", 1, f"hue=h={hue},noise=alls={noise}")
            rows.append((item, cond, name))
    return harness.imported_set(fs, tmp, rows)


def rate_all(page, url, touch, points):
    """Every trial: the clip plays, then a point is chosen and the slider moved (by keys
    or, for touch, a tap on it), and submitted; trial 2 is played again first."""
    if touch:
        page.send("Emulation.setTouchEmulationEnabled", {"enabled": True, "maxTouchPoints": 5})
    page.goto(url)
    page.wait_for("window.facestudy && window.facestudy.phase === 'instructions'", 60)
    online.press_button(page, "Continue", touch)
    n = 0
    while True:
        page.wait_for("['rating', 'end', 'questionnaire', 'finishing', 'done'].includes(window.facestudy.phase)", 60)
        if page.eval("window.facestudy.phase") != "rating":
            break
        if n == 1 and page.eval("!window.facestudy.playedAgain"):
            page.eval("window.facestudy.playedAgain = true")
            online.press_button(page, "Play again", touch)
            page.wait_for("window.facestudy.phase === 'trial'")
            continue
        label = points[n % len(points)]
        point = f"[...document.querySelectorAll('button.point')].find((b) => b.textContent.includes('{label}'))"
        page.wait_for(f"!!({point})")
        harness.tap(page, *harness.point_of(page, point), touch)
        slider = "document.getElementById('rating-realism')"
        if touch:
            harness.tap(page, *harness.point_of(page, slider, 0.8, 0.5), True)
        else:
            page.eval(f"{slider}.focus()")
            for _ in range(3):
                page.key("RIGHT")
        online.press_button(page, "Submit", touch)
        n += 1
        page.wait_for(f"window.facestudy.acked >= {n}", 30)
    page.wait_for("window.facestudy.phase === 'done'", 30)
    return n, page.eval("window.facestudy.ratings")


def serve(fs, proto, stimuli, study, tmp):
    port = serve_checks.free_port()
    server = subprocess.Popen([fs, "serve", "--protocol", proto, "--stimuli", stimuli, "--study", study,
                               "--port", str(port), "--quiet"], stdout=subprocess.DEVNULL,
                              stderr=open(os.path.join(tmp, os.path.basename(study) + ".log"), "wb"))
    time.sleep(1.0)
    return server, port


def dcr_part(fs, stimuli, tmp):
    """DCR: each clip after the reference, rated on P.910's impairment scale by keys."""
    proto = os.path.join(tmp, "dcr.toml")
    open(proto, "w").write(DCR)
    study = os.path.join(tmp, "dcr")
    server, port = serve(fs, proto, stimuli, study, tmp)
    b = cdp.Browser()
    try:
        page = b.new_page()
        page.goto(f"http://127.0.0.1:{port}/?participant=dcr1")
        page.wait_for("window.facestudy && window.facestudy.phase === 'instructions'", 60)
        page.key("SPACE")
        n = 0
        while True:
            page.wait_for("['trial', 'rating', 'done'].includes(window.facestudy.phase)", 60)
            phase = page.eval("window.facestudy.phase")
            if phase == "done":
                break
            if phase == "trial":  # the reference, then the clip: two passes before the rating
                page.wait_for("window.facestudy.phase === 'rating'", 30)
            text = page.eval("document.getElementById('screen').textContent")
            page.key("4")
            page.key("ENTER")
            n += 1
            page.wait_for(f"window.facestudy.acked >= {n} || window.facestudy.phase === 'done'", 30)
        drawn = page.eval("window.facestudy.stats.drawn")
    finally:
        b.close()
        server.terminate()
        server.wait()
    con = sqlite3.connect(f"file:{study}/study.sqlite?mode=ro", uri=True)
    rows = con.execute("SELECT p.condition_a, p.condition_b, r.value FROM ratings r JOIN planned_trials p "
                       "ON p.participant = r.participant AND p.trial = r.trial").fetchall()
    con.close()
    check(n == 2 and sorted(rows) == [("base", "ours", 4.0), ("base", "ours", 4.0)],
          f"DCR: each 'base' clip rated 4 by its key after the reference 'ours' ({rows})")
    check("Perceptible but not annoying" in text and drawn >= 2 * 2 * 30,
          f"DCR: P.910's impairment labels, the reference and the clip both played ({drawn} refreshes)")


def main():
    fs = os.path.abspath(sys.argv[1])
    if not cdp.find_chromium() or not shutil.which("ffmpeg"):
        print("skip: chromium or ffmpeg is not installed")
        return 77
    tmp = tempfile.mkdtemp(prefix="facestudy-rating-")
    stimuli = make_set(fs, tmp)
    proto = os.path.join(tmp, "mos.toml")
    open(proto, "w").write(PROTOCOL)
    study = os.path.join(tmp, "study")
    server, port = serve(fs, proto, stimuli, study, tmp)
    seen = {}
    try:
        for who, touch, points in (("mouse1", False, ["Excellent", "Fair", "Good", "Poor"]),
                                   ("touch2", True, ["Good", "Bad", "Excellent", "Fair"]),
                                   ("mouse3", False, ["Fair", "Good", "Excellent", "Bad"])):
            b = cdp.Browser()
            try:
                page = b.new_page()
                seen[who] = rate_all(page, f"http://127.0.0.1:{port}/?participant={who}", touch, points)
            finally:
                b.close()
    finally:
        server.terminate()
        server.wait()
    check(all(n == 4 for n, _ in seen.values()), f"each robot rated the 4 clips ({[n for n, _ in seen.values()]})")
    con = sqlite3.connect(f"file:{study}/study.sqlite?mode=ro", uri=True)
    rows = con.execute("SELECT participant, trial, question, value, first_move_s, submit_s, plays, watched "
                       "FROM ratings ORDER BY participant, trial, question").fetchall()
    con.close()
    page_values = sorted((t["trial"], q, r["value"]) for _, rs in seen.values() for t in rs
                         for q, r in zip(("quality", "realism"), t["ratings"]))
    stored_values = sorted((t, q, v) for _, t, q, v, *_ in rows)
    check(len(rows) == 24 and stored_values == page_values,
          f"the 24 ratings the page gave are stored as given ({len(rows)} rows)")
    labels = {"Bad": 1, "Poor": 2, "Fair": 3, "Good": 4, "Excellent": 5}
    first = sorted(r["ratings"][0]["value"] for r in seen["mouse1"][1])
    check(first == sorted(labels[x] for x in ["Excellent", "Fair", "Good", "Poor"]),
          f"the clicked ACR points are their P.910 values ({first})")
    sliders = [r["ratings"][1]["value"] for _, rs in seen.values() for r in rs]
    check(all(50 < v <= 100 for v in sliders), f"the sliders moved right of their middle by keys and taps ({sliders[:4]}...)")
    plays = sorted({(p, t): n for p, t, q, v, fm, sb, n, w in rows}.values())
    check(plays.count(2) == 3 and plays.count(1) == 9, f"the clip played again counts 2 plays, the others 1 ({plays})")
    check(all(w == 1.0 and sb > 0 and (fm is None or 0 <= fm <= sb) for *_, fm, sb, n, w in rows),
          "every clip watched to its end before its rating; first moves before the submits")
    out = os.path.join(tmp, "export")
    r = subprocess.run([fs, "export", "--study", study, "--out", out], capture_output=True, text=True)
    csv = os.path.join(out, "derivatives", "facestudy", "ratings.csv")
    lines = open(csv).read().splitlines() if os.path.exists(csv) else []
    check(r.returncode == 0 and len(lines) == 25, f"export writes ratings.csv ({len(lines)} lines)")
    a = subprocess.run([fs, "analyze", "--study", study, "--out", os.path.join(tmp, "analysis")],
                       capture_output=True, text=True)
    md = open(os.path.join(tmp, "analysis", "ratings.md")).read() if a.returncode == 0 else ""
    check(a.returncode == 0 and "## quality" in md and "## realism" in md and "subject model" in md,
          "analyze --study gives the mean opinion scores and the subject model per question" +
          ("" if a.returncode == 0 else ": " + a.stderr.strip()))
    dcr_part(fs, stimuli, tmp)
    return check.finish(tmp)


if __name__ == "__main__":
    sys.exit(main())
