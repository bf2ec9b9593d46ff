#!/usr/bin/env python3
"""The bad-input corpus: hundreds of malformed and hostile inputs over every command.

Each case makes its inputs in a folder of its own, runs one facestudy command on them
(60 s limit) and asserts what the README promises for bad input (a few `valid` cases are
good but degenerate data, which must exit 0 instead):
  - exit code 2;
  - exactly one line on stderr, "facestudy: <file>[:<line>]: <problem>", naming the file
    or the flag (the case's needle, a regular expression);
  - nothing left behind and nothing changed: the case folder holds exactly the files it
    held before, byte for byte (outputs are aimed into it), and no temporary sibling.
The disk-full cases need a small tmpfs, so root; otherwise they are skipped with a message.

  tests/corpus/run_corpus.py build/release/facestudy [--list] [--only SUBSTRING]
"""

import hashlib
import os
import re
import shutil
import stat
import subprocess
import sys
import tempfile
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import fixtures  # noqa: E402
import cases_data  # noqa: E402
import cases_files  # noqa: E402
import cases_sequences  # noqa: E402
import cases_special  # noqa: E402
import cases_study  # noqa: E402


def snapshot(folder):
    out = {}
    for base, dirs, files in os.walk(folder):
        for d in dirs:
            out[os.path.relpath(os.path.join(base, d), folder) + "/"] = "dir"
        for f in files:
            p = os.path.join(base, f)
            if not stat.S_ISREG(os.stat(p).st_mode):  # a named pipe: opening it would block
                out[os.path.relpath(p, folder)] = "special file"
                continue
            with open(p, "rb") as fh:
                out[os.path.relpath(p, folder)] = hashlib.sha256(fh.read()).hexdigest()
    return out


def run_case(fs_bin, world, case, folder):
    os.makedirs(folder)
    try:
        args = case.make(world, folder)
    except Exception as e:  # a broken case, not a finding about the program
        return "case setup failed: %r" % e
    before = snapshot(folder)
    t0 = time.monotonic()
    try:
        r = subprocess.run([fs_bin] + args, capture_output=True, text=True, timeout=60,
                           cwd=folder, errors="replace", env=case.env)
    except subprocess.TimeoutExpired:
        return "hang (over 60 s)"
    seconds = time.monotonic() - t0
    if case.valid:
        return check_valid(case, r, seconds)
    lines = r.stderr.splitlines()
    if r.returncode != 2:
        return "exit %d, expected 2: %s" % (r.returncode, r.stderr.strip()[:300])
    if len(lines) != 1:
        return "%d stderr lines, expected 1: %s" % (len(lines), r.stderr.strip()[:300])
    if not lines[0].startswith("facestudy: "):
        return "stderr does not start with 'facestudy: ': " + lines[0]
    if not re.search(case.needle, lines[0]):
        return "stderr '%s' lacks /%s/" % (lines[0], case.needle)
    after = snapshot(folder)
    if case.may_change:
        keep = lambda snap: {k: v for k, v in snap.items() if not k.startswith(case.may_change)}
        before, after = keep(before), keep(after)
    if case.post_check:
        problem = case.post_check(folder)
        if problem:
            return problem
    if after != before:
        added = sorted(set(after) - set(before))
        changed = sorted(k for k in before if k in after and before[k] != after[k])
        removed = sorted(set(before) - set(after))
        return "left or changed files: added %s changed %s removed %s" % (added, changed, removed)
    for sibling in os.listdir(os.path.dirname(folder)):
        if ".tmp-" in sibling or ".old-" in sibling:
            return "left a temporary sibling: " + sibling
    return "ok %.2f s: %s" % (seconds, lines[0])


def check_valid(case, r, seconds):
    """A good input (degenerate data, or a file that only warns): exit 0, nothing but
    warnings on stderr, the needle in stdout or stderr."""
    if r.returncode != 0:
        return "exit %d, expected 0: %s" % (r.returncode, r.stderr.strip()[:300])
    for line in r.stderr.splitlines():
        if not line.startswith("facestudy: warning: "):
            return "stderr holds more than warnings: " + line[:300]
    if not re.search(case.needle, r.stdout + r.stderr):
        return "output lacks /%s/: %s" % (case.needle, (r.stdout + r.stderr).strip()[-300:])
    return "ok %.2f s: valid input, exit 0" % seconds


def main():
    fs_bin = os.path.abspath(sys.argv[1])
    only = sys.argv[sys.argv.index("--only") + 1] if "--only" in sys.argv else ""
    all_cases = (cases_data.cases() + cases_files.cases() + cases_study.cases() +
                 cases_special.cases() + cases_sequences.cases() +
                 cases_sequences.ratings_cases())
    names = [c.name for c in all_cases]
    dup = {n for n in names if names.count(n) > 1}
    if dup:
        print("duplicate case names: %s" % sorted(dup))
        return 1
    if "--list" in sys.argv:
        for c in all_cases:
            print(c.name)
        return 0
    tmp = tempfile.mkdtemp(prefix="facestudy_corpus_")
    try:
        world = fixtures.World(fs_bin, os.path.join(tmp, "world"))
        failed, skipped, passed = [], [], 0
        for i, c in enumerate(all_cases):
            if only and only not in c.name:
                continue
            if c.skip():
                skipped.append("%s: %s" % (c.name, c.skip()))
                continue
            folder = os.path.join(tmp, "cases", "%03d" % i)
            try:
                result = run_case(fs_bin, world, c, folder)
            finally:
                if c.cleanup:
                    c.cleanup(folder)
            if result.startswith("ok"):
                passed += 1
                print("ok   %-48s %s" % (c.name, result[3:]))
            else:
                failed.append(c.name)
                print("FAIL %-48s %s" % (c.name, result))
        for s in skipped:
            print("skip " + s)
        print("corpus: %d cases, %d clean, %d failed, %d skipped" %
              (passed + len(failed), passed, len(failed), len(skipped)))
        return 1 if failed else 0
    finally:
        shutil.rmtree(tmp, ignore_errors=True)


if __name__ == "__main__":
    sys.exit(main())
