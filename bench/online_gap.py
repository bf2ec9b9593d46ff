#!/usr/bin/env python3
"""A 24-trial online session in headless chromium on an idle machine and on one loaded by
two compile jobs, side by side: the gap from an answer to the next pair's first frame
(median and 90th percentile), the trials repeated for dropped refreshes against the
protocol's cap ([online] max_repeat_fraction, 10 % by default: 2 of 24), and the session's
length. The robot watches each trial for WATCH_S seconds before it answers, as a person
does.

usage: bench/online_gap.py FACESTUDY [STIMULI] [--watch-s S] [--rounds N]

Exit 1 when a loaded session repeats more trials than its cap or its median gap exceeds
0.5 s (the issue's bound), 0 otherwise; 77 when chromium is absent.
"""

import json
import os
import re
import sqlite3
import shutil
import statistics
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
sys.path.insert(0, os.path.join(ROOT, "tests", "web"))
import browser_test  # noqa: E402
import cdp  # noqa: E402
import serve_checks  # noqa: E402


def load_jobs():
    """Two compile jobs of the project's own sources, in a loop, as a busy machine runs."""
    cc = json.load(open(os.path.join(ROOT, "build", "ci", "compile_commands.json")))
    heavy = [c for c in cc if c["file"].endswith(("web_server.cpp", "study_analysis.cpp",
                                                   "stimulus_set.cpp", "http_server.cpp"))][:2]
    procs = []
    for c in heavy:
        cmd = re.sub(r" -o \S+", " -o /dev/null", c["command"])
        procs.append(subprocess.Popen(["bash", "-c", f"cd {c['directory']} && while true; do {cmd} >/dev/null 2>&1; done"],
                                      start_new_session=True))
    return procs


def session(fs, proto, stimuli, tmp, name, watch_s):
    study = os.path.join(tmp, name)
    port = serve_checks.free_port()
    log = open(os.path.join(tmp, name + ".log"), "wb")
    server = subprocess.Popen([fs, "serve", "--protocol", proto, "--stimuli", stimuli, "--study", study,
                               "--port", str(port), "--quiet"], stdout=log, stderr=subprocess.STDOUT)
    time.sleep(1.0)
    b = cdp.Browser()
    try:
        page = b.new_page()
        start = time.monotonic()
        page.goto(f"http://127.0.0.1:{port}/?participant={name}")
        page.wait_for("window.facestudy && window.facestudy.phase === 'instructions'", 120)
        page.key("SPACE")
        answered = 0
        while True:
            page.wait_for("['trial', 'break', 'end', 'questionnaire'].includes(window.facestudy.phase) && "
                          "(window.facestudy.phase !== 'trial' || window.facestudy.stats.drawn > 2)", 120)
            phase = page.eval("window.facestudy.phase")
            if phase == "break":
                page.key("SPACE")
                page.wait_for("window.facestudy.phase !== 'break'")
                continue
            if phase != "trial":
                break
            time.sleep(watch_s)
            page.key("LEFT")
            answered += 1
            page.wait_for(f"window.facestudy.acked >= {answered} || window.facestudy.trial > {answered}", 120)
        seconds = time.monotonic() - start
        gaps = [g["ms"] for g in page.eval("window.facestudy.gapMs")]
        planned = page.eval("window.facestudy.planned || 0")
        load_ms = page.eval("window.facestudy.loadMs")
        ack_ms = page.eval("window.facestudy.ackMs")
    finally:
        b.close()
        server.terminate()
        server.wait()
    con = sqlite3.connect(f"file:{study}/study.sqlite?mode=ro", uri=True)
    repeats = con.execute("SELECT COUNT(*) FROM planned_trials WHERE repeat_of > 0").fetchone()[0]
    dropped = con.execute("SELECT COUNT(*) FROM frame_timing WHERE refreshes_dropped > 0").fetchone()[0]
    con.close()
    return {"gaps": gaps, "repeats": repeats, "dropped": dropped, "seconds": seconds, "planned": planned,
            "load_ms": load_ms, "ack_ms": ack_ms}


def main():
    fs = os.path.abspath(sys.argv[1])
    args = sys.argv[2:]
    watch_s = float(args[args.index("--watch-s") + 1]) if "--watch-s" in args else 1.5
    rounds = int(args[args.index("--rounds") + 1]) if "--rounds" in args else 1
    stimuli = args[0] if args and not args[0].startswith("--") else None
    if not cdp.find_chromium():
        print("skip: chromium is not installed")
        return 77
    tmp = tempfile.mkdtemp(prefix="facestudy-gap-")
    stimuli = stimuli or browser_test.make_stimuli(fs, tmp)
    proto = os.path.join(tmp, "p24.toml")
    with open(os.path.join(ROOT, "protocols", "quick.toml")) as src, open(proto, "w") as dst:
        dst.write(src.read().replace("blocks = 2", "blocks = 6").replace('stimuli = "../results/stimuli"\n', ""))
    print(f"machine: {os.cpu_count()} cores; 24 trials (4 pairs x 6 blocks), the robot answers after {watch_s} s")
    status, results = 0, {"idle": [], "loaded": []}
    for r in range(rounds):
        for kind in ("idle", "loaded"):
            jobs = load_jobs() if kind == "loaded" else []
            try:
                results[kind].append(session(fs, proto, stimuli, tmp, f"{kind}{r}", watch_s))
            finally:
                for j in jobs:
                    os.killpg(j.pid, 15)
    print(f"{'':8} {'median gap':>11} {'p90 gap':>9} {'repeats':>8} {'dropped':>8} {'session':>9}")
    for kind, runs in results.items():
        for x in runs:
            g = sorted(x["gaps"])
            med, p90 = statistics.median(g), g[int(0.9 * (len(g) - 1))]
            print(f"{kind:8} {med:9.0f} ms {p90:6.0f} ms {x['repeats']:5d}/2 {x['dropped']:8d} {x['seconds']:7.1f} s")
            print(f"{'':8} of which: the answer's acknowledgement {statistics.median(x['ack_ms']):.0f} ms, "
                  f"the next pair's loading left {statistics.median(x['load_ms']):.0f} ms (medians)")
            if kind == "loaded" and (x["repeats"] > 2 or med > 500):
                status = 1
    shutil.rmtree(tmp, ignore_errors=True)
    return status


if __name__ == "__main__":
    sys.exit(main())
