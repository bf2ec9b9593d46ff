#!/usr/bin/env python3
"""The layers, checked: every #include in the source tree against the rules below.

Dependencies run one way (docs/architecture.md): analysis and common include nothing of
runner/, stimuli/ or media/; media includes nothing of the other modules; stimuli includes
nothing of runner/, and its numeric core (mocap, model, actors, solve, retarget, metrics, capture)
nothing of media/, render/ or the stimulus set; the session core
(runner/session/session.*) includes no I/O (no store, window, web, video, SQLite); the
store, protocol, schedule and simulator know nothing of the window, the web server or the
command folder (cmd/); the window and the web server know nothing of each other; no stage
includes cmd/, which sits on top of them all. Exits 1 naming each forbidden include as FILE:LINE, 0 when there is none.

  check_layers.py [ROOT]      check the tree at ROOT (default: this checkout)
  check_layers.py --self-test check that a planted forbidden include is caught
"""
import os
import re
import sys
import tempfile

INCLUDE = re.compile(r'^\s*#\s*include\s*([<"])([^>"]+)[>"]')

# (files the rule covers: path prefixes, forbidden include prefixes, allowed exceptions)
RULES = [
    (("analysis/",), ("runner/", "stimuli/", "media/", "sqlite3.h", "GL", "EGL", "libav",
                      "GLFW", "boost/asio", "boost/beast"), ()),
    (("common/",), ("runner/", "stimuli/", "analysis/", "media/"), ()),
    (("stimuli/",), ("runner/",), ()),
    (("media/",), ("runner/", "stimuli/", "analysis/"), ()),
    (("stimuli/mocap/", "stimuli/model/", "stimuli/actors/", "stimuli/solve/", "stimuli/retarget/",
      "stimuli/metrics/", "stimuli/capture/"), ("media/", "stimuli/render/", "stimuli/stimulus_set/", "GL", "EGL",
                            "libav", "libswscale"), ()),
    (("runner/session/session.",), ("runner/", "stimuli/", "sqlite3.h", "GL", "libav",
                                    "boost/asio", "boost/beast", "fstream", "iostream", "cstdio"),
     ("runner/protocol/", "runner/schedule/", "runner/session/session.h")),
    (("runner/protocol/", "runner/schedule/", "runner/store/", "runner/simulate/",
      "runner/export/"), ("runner/present/", "runner/web/", "cmd/", "runner/playback/"), ()),
    (("runner/present/", "runner/playback/"), ("runner/web/", "cmd/"), ()),
    (("runner/web/",), ("runner/present/", "cmd/"), ()),
    (("runner/session/", "runner/input/"), ("cmd/", "runner/web/", "runner/present/"), ()),
    # The command folder sits on top: no stage includes it.
    (("analysis/", "common/", "media/", "stimuli/", "runner/"), ("cmd/",), ()),
]
SOURCE = (".h", ".hpp", ".cpp", ".cc")


def problems(root):
    found = []
    for top in ("analysis", "common", "media", "stimuli", "runner"):
        for d, _, files in os.walk(os.path.join(root, top)):
            for f in sorted(files):
                if not f.endswith(SOURCE):
                    continue
                path = os.path.join(d, f)
                rel = os.path.relpath(path, root).replace(os.sep, "/")
                rules = [r for r in RULES if rel.startswith(r[0])]
                if not rules:
                    continue
                with open(path, encoding="utf-8", errors="replace") as fh:
                    for n, line in enumerate(fh, 1):
                        m = INCLUDE.match(line)
                        if not m:
                            continue
                        inc = m.group(2)
                        for _, forbidden, allowed in rules:
                            if any(inc.startswith(a) for a in allowed):
                                continue
                            if any(inc.startswith(x) for x in forbidden):
                                found.append(f"{rel}:{n}: includes {inc}, which its layer may not")
                                break
    return found


def self_test():
    with tempfile.TemporaryDirectory() as t:
        os.makedirs(os.path.join(t, "analysis", "stats"))
        with open(os.path.join(t, "analysis", "stats", "x.cpp"), "w") as f:
            f.write('#include "analysis/stats/x.h"\n#include "runner/store/study_store.h"\n')
        os.makedirs(os.path.join(t, "runner", "session"))
        with open(os.path.join(t, "runner", "session", "session.cpp"), "w") as f:
            f.write('#include "runner/protocol/protocol.h"\n#include <sqlite3.h>\n')
        got = problems(t)
    want = ["analysis/stats/x.cpp:2:", "runner/session/session.cpp:2:"]
    ok = len(got) == 2 and all(g.startswith(w) for g, w in zip(sorted(got), want))
    print("layers self-test:", "caught both planted includes" if ok else f"FAILED: {got}")
    return 0 if ok else 1


def main():
    if sys.argv[1:] == ["--self-test"]:
        return self_test()
    root = sys.argv[1] if len(sys.argv) > 1 else os.path.join(os.path.dirname(__file__), "..", "..")
    found = problems(root)
    for p in found:
        print(p, file=sys.stderr)
    print(f"layers: {len(found)} forbidden include(s)")
    return 1 if found else 0


if __name__ == "__main__":
    sys.exit(main())
