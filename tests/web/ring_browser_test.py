#!/usr/bin/env python3
"""Clips too large to keep whole are decoded as rings, in headless chromium through
`facestudy serve`: two 4 s clips of 720 x 960 (331 MB each as bitmaps, 662 MB the pair)
play in lockstep over more than one loop while the renderer holds a few frames of each.

usage: ring_browser_test.py FACESTUDY

Checks: the page decodes both clips as rings; read-backs over the first loop and after it
show the frame index last drawn in both halves; the page's renderer process (its
proportional set size, PSS, after a memory-pressure signal has returned what the
allocator kept of the device check) stays under 512 MB (median of its samples; under
640 MB at most) while the pair plays, less than the pair's bitmaps alone would take; the answer is stored. Exit 0 when all pass, 1 otherwise; 77
when chromium or ffmpeg is absent.
"""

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
import serve_checks  # noqa: E402

check = harness.Checks()
W, H, SECONDS = 720, 960, 4
PROTOCOL = """[study]
name = "ring"
blocks = 2
seed = 4

[pairs]
from_manifest = true

[design]
pairs = [["one", "two"]]

[display]
refresh_hz = 60
movie_fps = 30

[timing]
policy = "paced-ok"
"""



def make_set(fs, tmp):
    for name, hue in (("one", 0), ("two", 120)):
        harness.ffmpeg_clip(os.path.join(tmp, name + ".mp4"), f"{W}x{H}", SECONDS, f"hue=h={hue}")
    return harness.imported_set(fs, tmp, [("clip", "one", "one.mp4"), ("clip", "two", "two.mp4")])


def matches(r):
    return all(r[h]["atDiff"] <= r[h]["diff"] + 1 and r[h]["atDiff"] < 2 for h in ("left", "right"))


def main():
    fs = os.path.abspath(sys.argv[1])
    if not cdp.find_chromium() or not shutil.which("ffmpeg"):
        print("skip: chromium or ffmpeg is not installed")
        return 77
    tmp = tempfile.mkdtemp(prefix="facestudy-ring-")
    stimuli = make_set(fs, tmp)
    proto = os.path.join(tmp, "ring.toml")
    open(proto, "w").write(PROTOCOL)
    port = serve_checks.free_port()
    server = subprocess.Popen([fs, "serve", "--protocol", proto, "--stimuli", stimuli, "--study",
                               os.path.join(tmp, "study"), "--port", str(port), "--quiet"],
                              stdout=subprocess.DEVNULL, stderr=open(os.path.join(tmp, "serve.log"), "wb"))
    time.sleep(1.0)
    b = cdp.Browser()
    try:
        page = b.new_page()
        page.goto(f"http://127.0.0.1:{port}/?participant=ring1")
        page.wait_for("window.facestudy && window.facestudy.phase === 'instructions'", 120)
        # What the allocator keeps of the device check's freed frames goes back (as under
        # memory pressure it would), so that what is measured is what the trial holds.
        page.send("Memory.simulatePressureNotification", {"level": "critical"})
        time.sleep(0.5)
        before = harness.pss_mb(b.proc.pid)
        page.key("SPACE")
        page.wait_for("window.facestudy.phase === 'trial' && window.facestudy.stats.drawn > 10", 120)
        rings = page.eval("[window.facestudy.clips.left.ring, window.facestudy.clips.right.ring]")
        check(rings == [True, True], f"both 720 x 960 clips are decoded as rings ({rings})")
        reads, sizes, start = [], [], time.monotonic()
        while time.monotonic() - start < SECONDS * 1.6:  # past the first loop
            sizes.append(harness.pss_mb(b.proc.pid))
            reads.append(page.eval("(() => { const s = window.facestudy; return Object.assign("
                                   "s.identifyShown(document.getElementById('pair'), s.clips.left, "
                                   "s.clips.right, s.stats.lastK), {lastK: s.stats.lastK, "
                                   "lastM: s.stats.lastM}); })()"))
            time.sleep(0.4)
        loops = max(r["lastM"] for r in reads) // (SECONDS * 30)
        held = page.eval("window.facestudy.clips.left.frames.filter((f) => f).length")
        page.key("LEFT")
        page.wait_for("window.facestudy.acked >= 1", 60)
    finally:
        b.close()
        server.terminate()
        server.wait()
    same = sum(1 for r in reads if matches(r))
    check(len(reads) >= 10 and same == len(reads) and loops >= 1,
          f"lockstep over {loops + 1} loops: {same} of {len(reads)} read-backs show the frame last drawn in both halves")
    whole = 2 * SECONDS * 30 * W * H * 4 / 1e6
    median, peak = sorted(sizes)[len(sizes) // 2], max(sizes)
    check(median < 512 and peak < 640 and peak < whole,
          f"the page's renderer {median:.0f} MB PSS (median of {len(sizes)} samples), {peak:.0f} MB at most, while "
          f"the pair plays, {before:.0f} MB before it (the pair's bitmaps alone: {whole:.0f} MB); {held} of the "
          f"left clip's {SECONDS * 30} frames held")
    con = sqlite3.connect(f"file:{tmp}/study/study.sqlite?mode=ro", uri=True)
    stored = con.execute("SELECT response_left FROM responses").fetchall()
    con.close()
    check(stored == [(1,)], f"the answer is stored ({stored})")
    return check.finish(tmp)


if __name__ == "__main__":
    sys.exit(main())
