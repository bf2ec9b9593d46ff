#!/usr/bin/env python3
"""The page's lockstep with two and with three clips in headless chromium: `facestudy
serve` over movies whose frames encode their index as a grey level and their clip as a
colour (tests/tools/index_movies.py), a participant driven over the DevTools protocol
(tests/web/cdp.py), the canvas read back while trials play.

usage: xab_browser_test.py FACESTUDY [--figures]

Sessions: a pair, an XAB trial with the reference above and one with it between, and a
pair asked two questions in turn (the second asked while the clips play on). In every
read-back each clip's rectangle (from the page's trialLayout) shows its own colour, and
every clip shows the frame index the page last drew. The store gets the pressed sides, a
second question's under its id in question_responses.
Exit 0 when all pass, 1 otherwise, 77 (skipped) without chromium. --figures plays longer
and reads back more, and prints the figures docs/timing.md quotes.
"""

import os
import shutil
import signal
import sqlite3
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
sys.path.insert(0, os.path.join(HERE, "..", "tools"))
import cdp  # noqa: E402
import index_movies  # noqa: E402
import serve_checks  # noqa: E402

failures = []
HOLD, SAMPLES = [10], [3]  # refreshes before the first read-back; read-backs per trial

DESIGNS = {"pairs": 'pairs = [["A", "B"]]',
           "reference_above": 'kind = "xab"\nlayout = "reference_above"',
           "reference_between": 'kind = "xab"\nlayout = "reference_between"',
           "two_questions": 'pairs = [["A", "B"]]\n\n[[design.question]]\nid = "lipsync"\n'
                            'prompt = "Which has better lip sync?"\n\n[[design.question]]\n'
                            'id = "realism"\nprompt = "Which is more realistic?"'}
QUESTIONS = {"two_questions": 2}  # questions per trial; 1 for the others

PROTOCOL = """[study]
name = "lockstep"
blocks = 2
seed = 4

[pairs]
from_manifest = true

[design]
{design}

[display]
refresh_hz = 60
movie_fps = 30

[timing]
policy = "paced-ok"

[instructions]
start = "Press any key."
"""

# Each clip's index grey (5 x 5 mean at 45 of 120 rows) and colour (at 100 of 120).
READBACK = """(() => {
  const s = window.facestudy, L = s.layout, c = document.getElementById('pair');
  const g = c.getContext('2d');
  const at = (r, row) => { const d = g.getImageData(Math.round(r.x + r.w / 2) - 2,
      Math.round(r.y + r.h * row / 120) - 2, 5, 5).data; const m = [0, 0, 0];
    for (let i = 0; i < d.length; i += 4) for (let k = 0; k < 3; ++k) m[k] += d[i + k] / 25;
    return m; };
  const out = { lastK: s.stats.lastK, clips: {} };
  for (const side of ['left', 'right', 'reference'])
    if (L[side] && (side !== 'reference' || s.clips.reference))
      out.clips[side] = { grey: at(L[side], 45), colour: at(L[side], 100) };
  return out; })()"""


def check(ok, what):
    print(("ok   " if ok else "FAIL ") + what, flush=True)
    if not ok:
        failures.append(what)


def colour_of(p):
    for name, ref in index_movies.COLOURS.items():
        if all(abs(p[i] - ref[i]) < 40 for i in range(3)):
            return name
    return None


def session(fs, kind, set_dir, tmp):
    proto = os.path.join(tmp, kind + ".toml")
    with open(proto, "w") as f:
        f.write(PROTOCOL.format(design=DESIGNS[kind]))
    study, port = os.path.join(tmp, kind), serve_checks.free_port()
    server = subprocess.Popen([fs, "serve", "--protocol", proto, "--stimuli", set_dir, "--study",
                               study, "--port", str(port), "--quiet"],
                              stdout=subprocess.PIPE, stderr=subprocess.DEVNULL)
    if not server.stdout.readline().decode().startswith("serving"):
        server.kill()
        return None
    b = cdp.Browser()
    page = b.new_page()
    readbacks, pressed = [], []
    try:
        page.goto(f"http://127.0.0.1:{port}/?participant=x1")
        page.wait_for("window.facestudy && window.facestudy.phase === 'instructions'")
        page.key("SPACE")
        for n in range(4):
            page.wait_for("window.facestudy.phase === 'break' || window.facestudy.phase === 'trial'", 60)
            if page.eval("window.facestudy.phase") == "break":
                page.key("SPACE")
            page.eval("window.facestudy.drawnAtStart = window.facestudy.stats.drawn")
            page.wait_for(f"window.facestudy.phase === 'trial' && window.facestudy.trial === {n + 1} && "
                          f"window.facestudy.stats.drawn > window.facestudy.drawnAtStart + {HOLD[0]}", 60)
            sides = []
            for q in range(QUESTIONS.get(kind, 1)):
                if q:  # the next question's prompt is shown, and the clips play on
                    page.wait_for(f"window.facestudy.stats.asked === {q} && "
                                  f"window.facestudy.stats.drawn > window.facestudy.drawnAtKey + {HOLD[0]}", 60)
                for i in range(SAMPLES[0]):
                    if i:
                        time.sleep(0.1)
                    readbacks.append(page.eval(READBACK))
                side = "LEFT" if (n + q) % 2 == 0 else "RIGHT"
                page.eval("window.facestudy.drawnAtKey = window.facestudy.stats.drawn")
                page.key(side)
                sides.append(side == "LEFT")
            pressed.append(sides)
            page.wait_for(f"window.facestudy.acked >= {n + 1}", 60)
    finally:
        page.close()
        b.close()
        server.send_signal(signal.SIGTERM)
        server.wait(timeout=20)
    con = sqlite3.connect(f"file:{study}/study.sqlite?mode=ro", uri=True)
    stored = [[bool(r[0])] for r in con.execute("SELECT response_left FROM responses ORDER BY trial")]
    if QUESTIONS.get(kind, 1) > 1:
        for trial, left in con.execute("SELECT trial, response_left FROM question_responses "
                                       "WHERE question = 'realism' ORDER BY trial"):
            if 1 <= trial <= len(stored):
                stored[trial - 1].append(bool(left))
    con.close()
    return readbacks, stored == pressed


def examine(kind, readbacks):
    same, problems, ks = 0, [], set()
    xab = kind.startswith("reference")
    want = {"left", "right"} | ({"reference"} if xab else set())
    for r in readbacks:
        clips = r["clips"]
        colours = {side: colour_of(c["colour"]) for side, c in clips.items()}
        if set(clips) != want or (xab and colours.get("reference") != "reference") or \
                sorted(colours[s] for s in ("left", "right")) != ["A", "B"]:
            problems.append(f"clips {colours}")
            continue
        idx = [index_movies.grey_index(sum(c["grey"]) / 3) for c in clips.values()]
        if all(i == r["lastK"] for i in idx):
            same += 1
            ks.add(r["lastK"])
        elif len(problems) < 5:
            problems.append(f"indices {idx}, last drawn {r['lastK']}")
    return same, ks, problems


def main():
    fs = os.path.abspath(sys.argv[1])
    figures = "--figures" in sys.argv
    if figures:
        HOLD[0], SAMPLES[0] = 20, 10
    if not cdp.find_chromium():
        print("skip: chromium is not installed")
        return 77
    tmp = tempfile.mkdtemp(prefix="facestudy-xab-web-")
    set_dir = index_movies.make_set(fs, tmp)
    for kind in DESIGNS:
        out = session(fs, kind, set_dir, tmp)
        if out is None:
            check(False, f"{kind}: serve did not start")
            continue
        readbacks, stored = out
        same, ks, problems = examine(kind, readbacks)
        clips = 3 if kind.startswith("reference") else 2
        questions = QUESTIONS.get(kind, 1)
        check(stored, f"{kind}: the pressed sides reach the store"
              + (f", the second question's under its id" if questions > 1 else ""))
        check(not problems and same == len(readbacks) == 4 * SAMPLES[0] * questions and len(ks) >= 3,
              f"{kind}: the frame index last drawn in all {clips} clips, each where the layout puts "
              f"it, in {same} of {len(readbacks)} canvas read-backs ({len(ks)} distinct indices)"
              + (f": {problems}" if problems else ""))
        if figures:
            print(f"figures: {kind}, {clips} clips: the frame index last drawn in every clip in {same} "
                  f"of {len(readbacks)} canvas read-backs (10 per trial, 0.1 s apart, 4 trials, "
                  f"{len(ks)} of {index_movies.FRAMES} indices seen)")
    print(f"{len(failures)} failure(s)")
    if not failures:
        shutil.rmtree(tmp)
    else:
        print("kept: " + tmp)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
