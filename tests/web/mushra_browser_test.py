#!/usr/bin/env python3
"""A MUSHRA trial in headless chromium through `facestudy serve`: the labelled reference
and 6 hidden clips (4 methods, the hidden reference and a quarter-resolution anchor that
serve makes), each 480 x 640 and 10 s at 30 fps, looping in lockstep on one scrubber.

usage: mushra_browser_test.py FACESTUDY

Checks: serve makes the anchor (decoded again: the reference's size and frame count); the
7 clips are decoded as rings; read-backs show the frame last drawn in every tile; a click
on the scrubber moves every clip to the frame clicked; Submit stays shut with every slider
moved until every clip has played through; the page's renderer stays at most 512 MB (the
median of its samples; 640 MB at most); the values set by mouse clicks are stored, one
per clip, with the clip's condition, its place in the order shown, its plays and the share
watched; the export's ratings.csv holds them. Exit 0 when all pass, 1 otherwise; 77 when
chromium or ffmpeg is absent.
"""

import csv
import os
import shutil
import socket
import sqlite3
import subprocess
import sys
import tempfile
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import cdp  # noqa: E402
import harness  # noqa: E402
import serve_checks  # noqa: E402

check = harness.Checks()
W, H, SECONDS, FPS = 480, 640, 10, 30
METHODS = (("ref", 0), ("m1", 60), ("m2", 120), ("m3", 180), ("m4", 240))
PROTOCOL = """[study]
name = "mushra"
blocks = 1
seed = 11

[pairs]
from_manifest = true

[design]
kind = "mushra"
reference = "ref"
anchors = ["quarter_resolution"]

[display]
refresh_hz = 60
movie_fps = 30

[timing]
policy = "paced-ok"
"""
TILES = "window.facestudy.clips.tiles"


def wait_listening(port, server, timeout):
    """Until serve accepts connections (it makes the anchors first)."""
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline and server.poll() is None:
        try:
            socket.create_connection(("127.0.0.1", port), 0.5).close()
            return
        except OSError:
            time.sleep(0.3)
    raise RuntimeError(f"serve did not start listening (exit {server.poll()})")


def make_set(fs, tmp):
    rows = []
    for name, hue in METHODS:
        harness.ffmpeg_clip(os.path.join(tmp, name + ".mp4"), f"{W}x{H}", SECONDS, f"hue=h={hue}")
        rows.append(("talk", name, name + ".mp4"))
    return harness.imported_set(fs, tmp, rows)


def lockstep(r):
    return all(t["atDiff"] <= t["diff"] + 1 and t["atDiff"] < 2 for t in r["tiles"])


def read_back(page):
    return page.eval(f"(() => {{ const s = window.facestudy; return {{ tiles: s.identifyTiles("
                     f"document.getElementById('pair'), {TILES}, s.stats.lastK), lastK: s.stats.lastK }}; }})()")


def probe_frames(path):
    out = subprocess.run(["ffprobe", "-v", "error", "-count_frames", "-select_streams", "v:0", "-show_entries",
                          "stream=width,height,nb_read_frames", "-of", "csv=p=0", path],
                         capture_output=True, text=True, check=True).stdout.strip()
    return [int(x) for x in out.split(",")]


def tap_on(page, js, fx=0.5):
    """A mouse click on the element `js` at fraction fx of its width, scrolled into view first
    (as a participant would scroll to it)."""
    page.eval(f"{js}.scrollIntoView({{block: 'center'}})")
    harness.tap(page, *harness.point_of(page, js, fx))


def play(page, browser, values):
    """Plays the trial: read-backs and memory while it loops, a scrub, the sliders set by
    clicks, Submit tried before and after every clip has played. Returns what was seen."""
    seen = {"reads": [], "pss": []}
    page.wait_for(f"window.facestudy.phase === 'trial' && window.facestudy.clips && {TILES} && "
                  "window.facestudy.stats.drawn > 10", 120)
    seen["rings"] = page.eval(f"{TILES}.map((c) => c.ring)")
    for i, fx in enumerate(values):  # each clip's slider clicked at its own place
        tap_on(page, f"document.querySelectorAll('.mushra input[type=range]')[{i + 1}]", fx)
    seen["set"] = page.eval("[...document.querySelectorAll('.mushra fieldset input[type=range]')].map((e) => Number(e.value))")
    seen["shut_early"] = page.eval("document.getElementById('rating-submit').disabled")
    for _ in range(8):
        seen["pss"].append(harness.pss_mb(browser.proc.pid))
        seen["reads"].append(read_back(page))
        time.sleep(0.4)
    tap_on(page, "document.getElementById('mushra-scrub')", 0.75)
    target = page.eval("Number(document.getElementById('mushra-scrub').value)")
    try:
        page.wait_for(f"window.facestudy.stats.scrubs >= 1 && window.facestudy.stats.lastK >= {target}", 60)
    except cdp.CdpError:
        print("the page after the scrub: " + str(page.eval("JSON.stringify([window.facestudy.stats, "
              f"window.facestudy.error, {TILES}.map((c) => c.frames.filter((f) => f).length)])")))
        raise
    seen["scrub"] = (target, read_back(page))
    start = time.monotonic()
    while page.eval("document.getElementById('rating-submit').disabled") and time.monotonic() - start < 120:
        seen["pss"].append(harness.pss_mb(browser.proc.pid))
        seen["reads"].append(read_back(page))
        time.sleep(0.5)
    seen["played_s"] = time.monotonic() - start
    seen["watched"] = page.eval("[...document.querySelectorAll('.mushra .played')].map((e) => e.textContent)")
    tap_on(page, "document.getElementById('rating-submit')")
    page.wait_for("window.facestudy.acked >= 1", 60)
    return seen


def stored_checks(tmp, fs, seen):
    con = sqlite3.connect(f"file:{tmp}/study/study.sqlite?mode=ro", uri=True)
    rows = con.execute("SELECT position, condition, value, plays, watched FROM ratings ORDER BY position").fetchall()
    con.close()
    conditions = sorted(r[1] for r in rows)
    check([r[0] for r in rows] == [1, 2, 3, 4, 5, 6] and
          conditions == sorted(["m1", "m2", "m3", "m4", "ref", "anchor_quarter_resolution"]),
          f"a rating per hidden clip, with its place in the order shown and its condition ({rows})")
    check([round(r[2], 6) for r in rows] == [round(v, 6) for v in seen["set"]],
          f"the values clicked are stored ({seen['set']})")
    check(all(r[3] >= 1 and r[4] >= 0.98 for r in rows), "each clip's plays and share watched stored")
    out = os.path.join(tmp, "export")
    subprocess.run([fs, "export", "--study", os.path.join(tmp, "study"), "--out", out], check=True,
                   stdout=subprocess.DEVNULL)
    table = list(csv.DictReader(open(os.path.join(out, "derivatives", "facestudy", "ratings.csv"))))
    check(len(table) == 6 and sorted(r["condition"] for r in table) == conditions and
          sorted(r["position"] for r in table) == ["1", "2", "3", "4", "5", "6"],
          "the export's ratings.csv has a row per clip with its condition and position")


def main():
    fs = os.path.abspath(sys.argv[1])
    if not cdp.find_chromium() or not shutil.which("ffmpeg"):
        print("skip: chromium or ffmpeg is not installed")
        return 77
    tmp = tempfile.mkdtemp(prefix="facestudy-mushra-")
    stimuli = make_set(fs, tmp)
    proto = os.path.join(tmp, "mushra.toml")
    open(proto, "w").write(PROTOCOL)
    port = serve_checks.free_port()
    log = open(os.path.join(tmp, "serve.log"), "wb")
    server = subprocess.Popen([fs, "serve", "--protocol", proto, "--stimuli", stimuli, "--study",
                               os.path.join(tmp, "study"), "--port", str(port), "--quiet"],
                              stdout=log, stderr=log)
    b = cdp.Browser()
    try:
        wait_listening(port, server, 180)
        anchor = os.path.join(stimuli, "anchors", "talk_ref_quarter_resolution.mp4")
        check(os.path.isfile(anchor) and probe_frames(anchor) == [W, H, SECONDS * FPS],
              f"serve made the anchor, {W} x {H} and {SECONDS * FPS} frames like the reference")
        page = b.new_page()
        page.goto(f"http://127.0.0.1:{port}/?participant=mushra1")
        page.wait_for("window.facestudy && window.facestudy.phase === 'instructions'", 120)
        page.send("Memory.simulatePressureNotification", {"level": "critical"})
        page.key("SPACE")
        seen = play(page, b, [0.15, 0.3, 0.45, 0.6, 0.75, 0.9])
    finally:
        b.close()
        server.terminate()
        server.wait()
    check(seen["rings"] == [True] * 7, f"the 7 clips are decoded as rings ({seen['rings']})")
    same = sum(1 for r in seen["reads"] if lockstep(r))
    check(len(seen["reads"]) >= 10 and same == len(seen["reads"]),
          f"lockstep: {same} of {len(seen['reads'])} read-backs show the frame last drawn in all 7 tiles")
    target, r = seen["scrub"]
    check(lockstep(r) and all(abs(t["k"] - target) < 45 for t in r["tiles"]),
          f"a click on the scrubber moves every clip to frame {target} ({[t['k'] for t in r['tiles']]})")
    check(seen["shut_early"], "Submit stays shut while the clips have not played through, sliders moved or not")
    check(all(w == "played" for w in seen["watched"]),
          f"Submit opens once every clip has played through ({seen['played_s']:.0f} s; {seen['watched']})")
    median, peak = sorted(seen["pss"])[len(seen["pss"]) // 2], max(seen["pss"])
    whole = 7 * SECONDS * FPS * W * H * 4 / 1e6
    check(median <= 512 and peak <= 640,
          f"the page's renderer {median:.0f} MB PSS (median of {len(seen['pss'])} samples), {peak:.0f} MB at most "
          f"(the 7 clips' bitmaps alone: {whole:.0f} MB)")
    stored_checks(tmp, fs, seen)
    return check.finish(tmp)


if __name__ == "__main__":
    sys.exit(main())
