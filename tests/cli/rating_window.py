#!/usr/bin/env python3
"""An ACR session in the lab window answered with the mouse, checked from outside the
program: `facestudy run` in a window under Xvfb, every click injected through the X server
(xdotool's XTEST), over the movies of tests/tools/index_movies.py (2 items x A, B).

usage: rating_window.py FACESTUDY

The protocol rates each clip on P.910's five points and a 0-100 slider. Each trial: the
clip plays once (1.2 s), then the rating screen; a grab of the window while the clip plays
shows one clip, centred; the test clicks a point (trial k: point k + 1), a place on the
slider's bar (trial k: at 0.2 + 0.2 k of its length), then Submit. From study.sqlite:
every trial's two ratings are the values clicked (the slider's within half a point), each
first move before its submit; the BIDS export and `analyze --study` take them. Exit 0 when
all pass, 1 otherwise, 77 (skipped) without Xvfb, xdotool or ffmpeg.

The rating screen's places are runner/present/rating_window.cpp's LayOutRating, in the
window's 960 x 640 text screen: two questions, the first's boxes of 172 x 70 px from
x = 30 every 182 px at y = 162, the slider's bar from x = 180, 600 px long, at y = 352 to
422, Submit at (370, 482) 220 x 56.
"""

import os
import shutil
import sqlite3
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "tools"))
sys.path.insert(0, HERE)
import index_movies  # noqa: E402
import xab_window  # noqa: E402  (start_display, Grab)

failures = []
PROTOCOL = """[study]
name = "acrwindow"
blocks = 1
seed = 4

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
fullscreen = false

[timing]
policy = "paced-ok"

[instructions]
start = "Press any key."
end = "Done."
"""
TRIALS = 4


def check(ok, what):
    print(("ok   " if ok else "FAIL ") + what, flush=True)
    if not ok:
        failures.append(what)


def point_xy(i):
    return 30 + 182 * i + 86, 162 + 35


def slider_xy(f):
    return 180 + round(600 * f), 352 + 35


def click(env, geo, xy):
    subprocess.run(["xdotool", "mousemove", "--sync", str(int(geo["X"]) + xy[0]), str(int(geo["Y"]) + xy[1]),
                    "click", "1"], env=env)
    time.sleep(0.15)


def grab(env, disp, geo):
    w, h = int(geo["WIDTH"]), int(geo["HEIGHT"])
    raw = subprocess.run(["ffmpeg", "-loglevel", "error", "-f", "x11grab", "-video_size", f"{w}x{h}",
                          "-i", f"{disp}+{geo['X']},{geo['Y']}", "-frames:v", "1", "-pix_fmt", "rgb24",
                          "-f", "rawvideo", "-"], capture_output=True, env=env).stdout
    return xab_window.Grab(raw, w, h) if len(raw) == w * h * 3 else None


def one_clip_centred(g):
    """Whether the grab shows one coloured clip, its centre within 4 px of the window's."""
    boxes = xab_window.clip_boxes(g)
    if len(boxes) != 1:
        return False, f"{len(boxes)} clips"
    (x0, y0, x1, y1), = boxes.values()
    return abs((x0 + x1) / 2 - g.w / 2) <= 4, f"clip from x {x0} to {x1} in {g.w}"


def session(fs, disp, set_dir, tmp):
    proto = os.path.join(tmp, "acr.toml")
    with open(proto, "w") as f:
        f.write(PROTOCOL)
    env = dict(os.environ, DISPLAY=disp)
    log = open(os.path.join(tmp, "run.log"), "w")
    run = subprocess.Popen([fs, "run", "--protocol", proto, "--stimuli", set_dir, "--participant", "P1",
                            "--study", os.path.join(tmp, "study")], stdout=log, stderr=log, env=env)
    wid = subprocess.run(["timeout", "20", "xdotool", "search", "--sync", "--name", "facestudy"],
                         capture_output=True, text=True, env=env).stdout.split()
    if not wid:
        run.kill()
        return None, []
    subprocess.run(["xdotool", "windowfocus", "--sync", wid[0]], env=env)
    geo = dict(line.split("=") for line in subprocess.run(
        ["xdotool", "getwindowgeometry", "--shell", wid[0]], capture_output=True, text=True,
        env=env).stdout.split())
    time.sleep(1.0)
    subprocess.run(["xdotool", "key", "space"], env=env)
    shots = []
    for k in range(TRIALS):
        time.sleep(0.5)
        shots.append(grab(env, disp, geo))  # the clip playing
        time.sleep(1.5)  # its 1.2 s, then the rating screen
        click(env, geo, point_xy(k))
        click(env, geo, slider_xy(0.2 + 0.2 * k))
        click(env, geo, (480, 510))
    time.sleep(1.0)
    subprocess.run(["xdotool", "key", "space"], env=env)  # the end text
    try:
        run.wait(timeout=30)
    except subprocess.TimeoutExpired:
        run.kill()
    return run.returncode, shots


def examine(fs, tmp, shots):
    for k, g in enumerate(shots):
        ok, what = one_clip_centred(g) if g else (False, "no grab")
        check(ok, f"trial {k + 1} plays one clip, centred ({what})")
    study = os.path.join(tmp, "study")
    con = sqlite3.connect(f"file:{study}/study.sqlite?mode=ro", uri=True)
    rows = con.execute("SELECT trial, question, value, first_move_s, submit_s FROM ratings "
                       "ORDER BY trial, question").fetchall()
    con.close()
    got = {(t, q): (v, m, s) for t, q, v, m, s in rows}
    check(len(rows) == 2 * TRIALS, f"{len(rows)} ratings stored ({2 * TRIALS} clicked)")
    for k in range(TRIALS):
        q = got.get((k + 1, "quality"))
        r = got.get((k + 1, "realism"))
        check(q is not None and q[0] == k + 1, f"trial {k + 1}: the point clicked, {k + 1}, stored ({q})")
        want = 100 * (0.2 + 0.2 * k)
        check(r is not None and abs(r[0] - want) <= 0.5, f"trial {k + 1}: the slider at {want:.0f} ({r})")
        check(all(x is not None and 0 <= x[1] <= x[2] for x in (q, r)),
              f"trial {k + 1}: each first move before its submit")
    out = subprocess.run([fs, "analyze", "--study", study, "--out", os.path.join(tmp, "analysis")],
                         capture_output=True, text=True)
    check(out.returncode == 0 and "ratings" in out.stdout, "analyze --study reads the ratings: "
          + (out.stdout.strip().splitlines() or [out.stderr.strip()])[0])


def main():
    fs = os.path.abspath(sys.argv[1])
    if not all(shutil.which(t) for t in ("Xvfb", "xdotool", "ffmpeg")):
        print("skip: Xvfb, xdotool or ffmpeg missing")
        return 77
    tmp = tempfile.mkdtemp(prefix="facestudy-rating-window-")
    set_dir = index_movies.make_set(fs, tmp)
    disp, xvfb = xab_window.start_display()
    try:
        rc, shots = session(fs, disp, set_dir, tmp)
        check(rc == 0, f"facestudy run ended with {rc} (log: {os.path.join(tmp, 'run.log')})")
        if rc is not None:
            examine(fs, tmp, shots)
    finally:
        xvfb.terminate()
    print("all passed" if not failures else f"{len(failures)} failed")
    if not failures:
        shutil.rmtree(tmp, ignore_errors=True)
    else:
        print("kept: " + tmp)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
