#!/usr/bin/env python3
"""Running an online study as a lab does, end to end: `facestudy serve` with a Prolific
protocol, headless chromium robots and a second browser on the dashboard.

usage: online_browser_test.py FACESTUDY

Checks: one robot passes the device check, gives consent and answers every trial by mouse
clicks; one answers by touch (CDP Input.dispatchTouchEvent); one without WebCodecs
is turned away with its reason and the screen-out link; a second browser on /admin sees
the robots' states change while they work; /admin without the token is 401, wrong tokens
are rate-limited, a browser's <script> shows as text, the token is in no log; 30 HTTP
robots over 6 cells with a quota of 5 fill them evenly and three that leave midway have
their places given again; `approvals` gives the right Prolific ids, 0600, and no export
holds one; `links --prolific` prints Prolific's placeholders. Exit 0 when all pass, 1
otherwise; 77 (skipped) when chromium is absent.
"""

import json
import os
import sqlite3
import subprocess
import sys
import tempfile
import threading
import time
import urllib.error
import urllib.request

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import browser_test  # noqa: E402  (make_stimuli, finish_questionnaire)
import cdp  # noqa: E402
import harness  # noqa: E402
import serve_checks  # noqa: E402

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
QUICK = os.path.join(ROOT, "protocols", "quick.toml")
failures = []
ONLINE = """
[online]
completion_code = "DONE2026"
completion_url = "https://app.prolific.com/submissions/complete?cc=DONE2026"
screen_out_code = "NOFIT01"
prolific_study_id = "st0001"
consent = "This study records your answers, without your name. Do you agree to take part?"
"""
CELLS = """
[online]
cells = 6
quota_per_cell = 5
abandon_after_minutes = 0.05
"""


def check(ok, what):
    print(("ok   " if ok else "FAIL ") + what, flush=True)
    if not ok:
        failures.append(what)


def protocol(tmp, name, online):
    path = os.path.join(tmp, name)
    with open(QUICK) as src, open(path, "w") as dst:
        dst.write(src.read().replace('stimuli = "../results/stimuli"\n', "") + online)
    return path


class Server:
    def __init__(self, fs, proto, stimuli, study, *extra):
        self.port = serve_checks.free_port()
        self.log = os.path.join(os.path.dirname(study), os.path.basename(study) + ".log")
        self.proc = subprocess.Popen([fs, "serve", "--protocol", proto, "--stimuli", stimuli,
                                      "--study", study, "--port", str(self.port), *extra],
                                     stdout=open(self.log, "wb"), stderr=subprocess.STDOUT)
        deadline = time.monotonic() + 30
        while "dashboard:" not in open(self.log).read():
            if time.monotonic() > deadline or self.proc.poll() is not None:
                raise RuntimeError("serve did not start: " + open(self.log).read())
            time.sleep(0.1)
        self.token = open(os.path.join(study, "admin_token")).read().strip()
        self.url = f"http://127.0.0.1:{self.port}"

    def stop(self):
        self.proc.terminate()
        self.proc.wait(timeout=20)
        return open(self.log).read()


def http(url, body=None, token=None, headers=None):
    """(status, body text) of a GET, or of a JSON POST when `body` is given."""
    h = dict(headers or {})
    data = None
    if body is not None:
        data, h["Content-Type"] = json.dumps(body).encode(), "application/json"
    if token:
        h["Authorization"] = "Bearer " + token
    req = urllib.request.Request(url, data=data, headers=h)
    try:
        with urllib.request.urlopen(req, timeout=30) as r:
            return r.status, r.read().decode()
    except urllib.error.HTTPError as e:
        return e.code, e.read().decode()


class NoRedirect(urllib.request.HTTPRedirectHandler):
    def redirect_request(self, *args, **kwargs):
        return None


def admin_cookie(server):
    opener = urllib.request.build_opener(NoRedirect)
    try:
        opener.open(server.url + "/admin?token=" + server.token, timeout=10)
    except urllib.error.HTTPError as e:
        return e.headers["Set-Cookie"].split(";")[0]
    raise RuntimeError("no redirect from the admin token")


def db_rows(study, sql, args=()):
    con = sqlite3.connect(f"file:{study}/study.sqlite?mode=ro", uri=True)
    try:
        return con.execute(sql, args).fetchall()
    finally:
        con.close()


# --- the robots in browsers -------------------------------------------------------------

def button(text):
    return f"[...document.querySelectorAll('#screen button')].find((b) => b.textContent.startsWith('{text}'))"


def press_button(page, text, touch):
    page.wait_for(f"!!({button(text)})")
    harness.tap(page, *harness.point_of(page, button(text)), touch)


def robot(page, url, touch, sides, midway=lambda: None):
    """One participant by mouse (or touch): consent, instructions, every trial chosen by a
    click or tap on a clip, the questionnaire by keys; midway() is called after the third
    trial is stored. Returns {trial: side}."""
    if touch:
        page.send("Emulation.setTouchEmulationEnabled", {"enabled": True, "maxTouchPoints": 5})
    page.goto(url)
    page.wait_for("window.facestudy && window.facestudy.phase === 'consent'", 60)
    press_button(page, "I agree", touch)
    page.wait_for("window.facestudy.phase === 'instructions'")
    press_button(page, "Continue", touch)
    chosen, n = {}, 0
    while True:
        page.wait_for("['trial', 'break', 'end', 'questionnaire'].includes(window.facestudy.phase) && "
                      "(window.facestudy.phase !== 'trial' || window.facestudy.stats.drawn > 5)", 60)
        p = page.eval("window.facestudy.phase")
        if p == "break":
            press_button(page, "Continue", touch)
            page.wait_for("window.facestudy.phase !== 'break'")
            continue
        if p != "trial":
            break
        trial = page.eval("window.facestudy.trial")
        # The trial's own frames, not the session's count so far: its clips are playing, so
        # the page takes a click on them (one before their first frame is ignored, as it is
        # for a person, who would click again: so does the robot, twice at most).
        page.eval("window.facestudy.drawnAtStart = window.facestudy.stats.drawn")
        page.wait_for("window.facestudy.stats.drawn > window.facestudy.drawnAtStart + 10", 60)
        side = sides[n % len(sides)]
        n += 1
        for attempt in range(3):
            harness.tap(page, *harness.point_of(page, "document.getElementById('pair')",
                                                0.25 if side == "left" else 0.75), touch)
            try:
                page.wait_for(f"window.facestudy.acked >= {len(chosen) + 1}", 20)
                break
            except cdp.CdpError:
                if attempt == 2 or page.eval("window.facestudy.trial") != trial:
                    raise
        chosen[trial] = side
        if len(chosen) == 3:
            midway()
    browser_test.finish_questionnaire(page)
    return chosen, page.eval("window.facestudy.answeredBy")


def watch_admin(server, seen, stop):
    """A second browser on the dashboard: every participant's states as its table shows them."""
    b = cdp.Browser()
    try:
        page = b.new_page()
        page.goto(server.url + "/admin?token=" + server.token)
        page.wait_for("document.querySelector('#participants tbody') && location.pathname === '/admin'")
        seen["url"] = page.eval("location.href")
        while not stop.is_set():
            rows = page.eval("[...document.querySelectorAll('#participants tbody tr')].map((r) => "
                             "[r.dataset.participant, r.children[1].textContent, r.children[5].textContent])") or []
            for pid, state, browser in rows:
                seen.setdefault(pid, [])
                if not seen[pid] or seen[pid][-1] != state:
                    seen[pid].append(state)
                seen.setdefault("browsers", set()).add(browser)
            seen["pwned"] = page.eval("window.pwned === 1")
            time.sleep(0.2)
    finally:
        b.close()


def wait_until(done, timeout_s=30):
    """Until done() (what the dashboard's watcher has seen), or timeout_s: a robot pauses,
    or the test waits, so that a loaded machine's slow dashboard (its state made at most
    every 2 s, polled once a second) cannot miss what it checks."""
    deadline = time.monotonic() + timeout_s
    while time.monotonic() < deadline and not done():
        time.sleep(0.2)


def wait_seen(seen, state, timeout_s=30):
    """Until the watcher sees a participant whose latest state is `state`."""
    wait_until(lambda: any(k.startswith("w") and v and v[-1] == state for k, v in list(seen.items())),
               timeout_s)


def browsers_part(fs, stimuli, tmp):
    proto = protocol(tmp, "prolific.toml", ONLINE)
    study = os.path.join(tmp, "prolific")
    server = Server(fs, proto, stimuli, study)
    seen, stop = {}, threading.Event()
    watcher = threading.Thread(target=watch_admin, args=(server, seen, stop))
    watcher.start()
    try:
        prolific = server.url + "/?PROLIFIC_PID={}&STUDY_ID=st0001&SESSION_ID=se{}"
        b = cdp.Browser()
        page = b.new_page()
        seen_busy = lambda: wait_seen(seen, "in progress")
        mouse, by_mouse = robot(page, prolific.format("5fmouse0001", 1), False, ["left", "right", "right"],
                                seen_busy)
        page.close()
        page = b.new_page()
        touch, by_touch = robot(page, prolific.format("5ftouch0002", 2), True, ["right", "left"], seen_busy)
        b.close()
        check(all(a == ["mouse"] for a in by_mouse) and all(a == ["touch"] for a in by_touch),
              f"the page saw mouse clicks and touches ({by_mouse[0]}, {by_touch[0]})")
        # A browser without WebCodecs (as Firefox before 130): its interfaces removed before
        # the page's scripts run (chromium's flags cannot turn them off in headless mode).
        no_codecs = cdp.Browser()
        page = no_codecs.new_page()
        page.send("Page.addScriptToEvaluateOnNewDocument", {"source": "delete window.VideoDecoder; "
                  "delete window.VideoEncoder; delete window.EncodedVideoChunk;"})
        page.goto(prolific.format("5fnocodec003", 3))
        page.wait_for("window.facestudy && window.facestudy.phase === 'screened out'", 60)
        text = page.eval("document.getElementById('screen').textContent")
        link = page.eval("(document.getElementById('screen-out-link') || {}).href")
        no_codecs.close()
        check("cannot decode the study's videos" in text and "NOFIT01" in text and
              link == "https://app.prolific.com/submissions/complete?cc=NOFIT01",
              f"a browser without WebCodecs is turned away in words, with the screen-out link ({link})")
        # One who leaves midway, and one whose browser names itself <script>.
        status, j = http(server.url + "/api/join", {"PROLIFIC_PID": "5fleaves0004", "STUDY_ID": "st0001"})
        j = json.loads(j)
        http(server.url + "/api/consent", {"accepted": True}, j["token"])
        s = json.loads(http(server.url + "/api/session", {"refresh_hz": 60, "client": {
            "userAgent": "<script>window.pwned=1</script><img src=x onerror='window.pwned=1'>"}}, j["token"])[1])
        t = j["plan"][0]
        http(server.url + "/api/trial", {"session": s["session"], "trial": 1, "expression": t["expression"],
                                         "a_left": t["a_left"], "response": "left", "rt_s": 1.0,
                                         "refreshes_shown": 60, "refreshes_dropped": 0,
                                         "interval_ms_max": 17, "work_ms_median": 1, "focus_lost": 0}, j["token"])
        check(http(server.url + "/api/join", {"participant": "<script>"})[0] == 400,
              "a participant id of <script> is refused (400)")
        wait_until(lambda: any("<script>" in b for b in list(seen.get("browsers", ()))) and
                   any(k.startswith("w") and v and v[-1] == "screened out" for k, v in list(seen.items())))
    finally:
        stop.set()
        watcher.join()
    log = server.stop()
    return study, server, mouse, touch, seen, log


def browser_checks(fs, study, server, mouse, touch, seen, log, tmp):
    rows = dict(db_rows(study, "SELECT p.id, p.finished FROM participants p"))
    pseudonyms = {pid for pid, in db_rows(study, "SELECT participant FROM online_participants WHERE device_passed = 1")}
    for name, chosen in (("mouse clicks", mouse), ("touches", touch)):
        pid = [p for p in pseudonyms if rows.get(p) == 1 and
               dict(db_rows(study, "SELECT trial, response_left FROM responses WHERE participant = ?", (p,)))
               == {t: int(side == "left") for t, side in chosen.items()}]
        check(len(pid) == 1, f"the trials answered by {name} are stored as chosen ({len(chosen)} trials)")
    consented = db_rows(study, "SELECT COUNT(*) FROM online_participants WHERE consented IS NOT NULL")[0][0]
    check(consented == 3, f"consent stored with its time for the 3 who gave it ({consented})")
    failed = db_rows(study, "SELECT device_check FROM online_participants WHERE device_passed = 0")
    check(len(failed) == 1 and json.loads(failed[0][0])["webcodecs"] is False,
          "the failed device check is stored with its findings")
    states = [v for k, v in seen.items() if k.startswith("w")]
    full = [s for s in states if s[:1] == ["joined"] and "in progress" in s and s[-1] == "finished"]
    check(len(full) == 2, f"the dashboard saw both robots go joined -> in progress -> finished ({states})")
    check(any(s[-1] == "screened out" for s in states), "the dashboard shows the screened-out robot")
    check(seen.get("url", "").endswith("/admin") and server.token not in seen.get("url", ""),
          f"the dashboard's URL keeps no token ({seen.get('url')})")
    check(any("<script>" in b for b in seen.get("browsers", ())) and not seen.get("pwned"),
          "a browser's <script> shows as text on the dashboard, and runs nowhere")
    check(server.token not in log and server.token not in "".join(open(os.path.join(study, f)).read()
                                                                for f in ("prolific_ids.csv",)),
          "the admin token is in no log line")
    r = subprocess.run([fs, "approvals", "--study", study], capture_output=True, text=True)
    approve = open(os.path.join(study, "approve.csv")).read().split() if r.returncode == 0 else []
    review = open(os.path.join(study, "review.csv")).read() if r.returncode == 0 else ""
    check(approve == ["participant_id", "5fmouse0001", "5ftouch0002"] or
          approve == ["participant_id", "5ftouch0002", "5fmouse0001"],
          f"approvals: the two who finished ({r.stdout.strip()})")
    check("5fnocodec003,w" in review and "screened out" in review and "5fleaves0004" in review and
          "did not finish" in review, "approvals: the screened-out and the leaver listed to review")
    modes = [oct(os.stat(os.path.join(study, f)).st_mode & 0o777) for f in ("prolific_ids.csv", "approve.csv", "review.csv")]
    check(modes == ["0o600"] * 3, f"the Prolific id files are 0600 ({modes})")
    out = os.path.join(tmp, "export")
    subprocess.run([fs, "export", "--study", study, "--out", out], check=True, capture_output=True)
    leaked = [os.path.join(d, f) for d, _, fs_ in os.walk(out) for f in fs_
              if "5fmouse0001" in open(os.path.join(d, f), errors="replace").read()]
    check(not leaked, f"no export holds a Prolific id ({leaked})")


# --- the quota, with robots over HTTP ---------------------------------------------------

def http_robot(url, pid, trials=None):
    """Joins and answers `trials` trials (all: None) and finishes; returns the cell, or the
    join's status when refused."""
    status, body = http(url + "/api/join", {"participant": pid})
    if status != 200:
        return status
    j = json.loads(body)
    s = json.loads(http(url + "/api/session", {"refresh_hz": 60, "client": {}}, j["token"])[1])["session"]
    plan, n = j["plan"], 0
    nxt = j["next"]
    while nxt <= len(plan) and (trials is None or n < trials):
        t = plan[nxt - 1]
        r = json.loads(http(url + "/api/trial", {"session": s, "trial": t["trial"], "expression": t["expression"],
                                                 "a_left": t["a_left"], "response": "left", "rt_s": 1.0,
                                                 "refreshes_shown": 60, "refreshes_dropped": 0,
                                                 "interval_ms_max": 17, "work_ms_median": 1,
                                                 "focus_lost": 0}, j["token"])[1])
        plan, nxt, n = r["plan"], r["next"], n + 1
    if trials is None:
        http(url + "/api/finish", {"session": s, "answers": {"gender": "other", "age": "40"}}, j["token"])
    return j["online"]["cell"]


def quota_part(fs, stimuli, tmp):
    proto = protocol(tmp, "cells.toml", CELLS)
    study = os.path.join(tmp, "cells")
    server = Server(fs, proto, stimuli, study, "--joins-per-address", "1000",  # one address, 34 robots
                    "--rate-per-address", "100000", "--rate-per-session", "100000")
    try:
        cells = [http_robot(server.url, f"r{i:02d}", trials=2 if i in (4, 11, 23) else None) for i in range(30)]
        full = http_robot(server.url, "r30")
        time.sleep(3.5)  # the three who left midway are silent past abandon_after_minutes (3 s)
        again = [http_robot(server.url, f"r{i}") for i in (31, 32, 33)]
        refused = http_robot(server.url, "r34")
        cookie = admin_cookie(server)
        state = json.loads(http(server.url + "/admin/api/state", headers={"Cookie": cookie})[1])
    finally:
        server.stop()
    counts = [cells.count(c) for c in range(1, 7)]
    check(counts == [5] * 6, f"30 robots fill 6 cells evenly: {counts}")
    check(full == 409 and refused == 409, f"with every place held a newcomer is refused ({full}, {refused})")
    left = sorted(cells[i] for i in (4, 11, 23))
    check(sorted(again) == left, f"the places of the 3 who left go to the next 3 (cells {left} -> {sorted(again)})")
    finished = [c["finished"] for c in state["cells"]]
    abandoned = sum(c["abandoned"] for c in state["cells"])
    check(max(finished) - min(finished) <= 1 and sum(finished) == 30 and abandoned == 3 and
          state["counts"]["abandoned"] == 3,
          f"the dashboard's cells: finished {finished}, {abandoned} abandoned")


def door_part(fs, stimuli, tmp):
    proto = protocol(tmp, "door.toml", "")
    study = os.path.join(tmp, "door")
    server = Server(fs, proto, stimuli, study)
    try:
        status, body = http(server.url + "/admin")
        check(status == 401 and body == "unauthorized\n", f"/admin without the token: {status} {body!r}")
        statuses = [http(server.url + f"/admin?token=guess{i:03d}")[0] for i in range(100)]
        check(statuses.count(401) == 10 and statuses.count(429) == 90,
              f"100 wrong tokens: {statuses.count(401)} refused, then {statuses.count(429)} rate-limited")
    finally:
        log = server.stop()
    check(server.token not in log and "dashboard: " in log and "token is in" in log,
          "serve's output names where the token is, never the token")
    r = subprocess.run([fs, "links", "--prolific", "--protocol", protocol(tmp, "p2.toml", ONLINE),
                        "--base-url", "https://study.example.org/face/"], capture_output=True, text=True)
    check(r.returncode == 0 and "https://study.example.org/face/?PROLIFIC_PID={{%PROLIFIC_PID%}}&STUDY_ID="
          "{{%STUDY_ID%}}&SESSION_ID={{%SESSION_ID%}}" in r.stdout and "cc=DONE2026" in r.stdout and
          "cc=NOFIT01" in r.stdout and not r.stderr, "links --prolific: the study URL and the codes")


def main():
    fs = os.path.abspath(sys.argv[1])
    if not cdp.find_chromium():
        print("skip: chromium is not installed (scripts/setup-debian.sh installs it)")
        return 77
    tmp = tempfile.mkdtemp(prefix="facestudy-online-")
    stimuli = os.environ.get("FACESTUDY_WEB_STIMULI") or browser_test.make_stimuli(fs, tmp)
    door_part(fs, stimuli, tmp)
    quota_part(fs, stimuli, tmp)
    browser_checks(fs, *browsers_part(fs, stimuli, tmp), tmp)
    print(f"{len(failures)} failure(s)")
    if not failures:
        subprocess.run(["rm", "-rf", tmp])
    else:
        print("kept: " + tmp)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
