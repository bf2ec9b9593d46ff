"""What the browser tests share: their ok/FAIL lines and exit code, and movies made by
ffmpeg for a stimulus set that `facestudy import` reads."""

import os
import shutil
import subprocess
import sys


class Checks:
    """ok/FAIL lines as the checks pass or fail; finish() removes the test's folder when
    all passed (keeps it, and says so, otherwise) and returns the exit code."""

    def __init__(self):
        self.failures = []

    def __call__(self, ok, what):
        print(("ok   " if ok else "FAIL ") + what, flush=True)
        if not ok:
            self.failures.append(what)

    def finish(self, tmp):
        print(f"{len(self.failures)} failure(s)")
        if not self.failures:
            shutil.rmtree(tmp, ignore_errors=True)
        else:
            print("kept: " + tmp)
        return 1 if self.failures else 0


def ffmpeg_clip(path, size, seconds, vf):
    """An H.264 4:2:0 MP4 with its index first: ffmpeg's testsrc2 at 30 fps, filtered by `vf`."""
    subprocess.run(["ffmpeg", "-v", "error", "-y", "-f", "lavfi", "-i",
                    f"testsrc2=size={size}:rate=30:duration={seconds}", "-vf", vf,
                    "-c:v", "libx264", "-preset", "ultrafast", "-pix_fmt", "yuv420p",
                    "-movflags", "+faststart", path], check=True)


def imported_set(fs, tmp, rows):
    """The stimulus set of `rows` [(item, condition, movie file in tmp)], by facestudy import."""
    with open(os.path.join(tmp, "conditions.csv"), "w") as f:
        f.write("item,condition,movie\n" + "".join(f"{i},{c},{m}\n" for i, c, m in rows))
    out = os.path.join(tmp, "set")
    subprocess.run([fs, "import", "--conditions", os.path.join(tmp, "conditions.csv"), "--out", out,
                    "--quiet"], check=True, stdout=sys.stderr)
    return out


def point_of(page, js_rect, fx=0.5, fy=0.5):
    """The page point at fractions (fx, fy) of the element `js_rect` (a JS expression)."""
    r = page.eval(f"(() => {{ const r = {js_rect}.getBoundingClientRect(); "
                  "return {x: r.left, y: r.top, w: r.width, h: r.height}; })()")
    return r["x"] + fx * r["w"], r["y"] + fy * r["h"]


def tap(page, x, y, touch=False):
    """A click (or, with `touch`, a tap) at page point (x, y), through the input pipeline."""
    if touch:
        page.send("Input.dispatchTouchEvent", {"type": "touchStart", "touchPoints": [{"x": x, "y": y}]})
        page.send("Input.dispatchTouchEvent", {"type": "touchEnd", "touchPoints": []})
    else:
        for kind in ("mousePressed", "mouseReleased"):
            page.send("Input.dispatchMouseEvent", {"type": kind, "x": x, "y": y, "button": "left",
                                                   "clickCount": 1})


def descendants(pid):
    kids = {}
    for d in os.listdir("/proc"):
        if d.isdigit():
            try:
                ppid = int(open(f"/proc/{d}/stat").read().rsplit(")", 1)[1].split()[1])
            except (OSError, IndexError, ValueError):
                continue
            kids.setdefault(ppid, []).append(int(d))
    out, todo = [], [pid]
    while todo:
        p = todo.pop()
        out.append(p)
        todo.extend(kids.get(p, []))
    return out


def pss_mb(pid):
    """The proportional set size of the renderers among a process's descendants (the
    page, its worker and what they hold), MB."""
    total = 0
    for p in descendants(pid):
        try:
            if b"--type=renderer" not in open(f"/proc/{p}/cmdline", "rb").read():
                continue
            for line in open(f"/proc/{p}/smaps_rollup"):
                if line.startswith("Pss:"):
                    total += int(line.split()[1])
        except OSError:
            pass
    return total / 1024
