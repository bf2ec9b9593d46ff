#!/usr/bin/env bash
# Compares two `facestudy demo` folders, for a change that must not change what the demo
# writes (a refactoring, or a change that only adds): results.json value by value, and
# every file of the export, the stimulus set and the analysis tables byte for byte. A key
# that only the second results.json has is listed as new, not as a difference (a new
# result beside the old ones); a key it lost, or any other change, is a difference.
# Prints each difference and a last line "compare_demo: N files compared, D differ, K new
# keys in results.json"; exits 0 when nothing differs, 1 when something does, 2 on bad
# arguments.
#
# What is left out, and why: the report (report.html, report.md) and the figures hold the
# run's own timing and file paths; the study databases (study/, visual_study/) hold the
# sessions' clock times and machine; the window session's timing varies from run to run.
# Their contents are covered by results.json and the export, which are made from them.
#
# usage: scripts/compare_demo.sh BEFORE AFTER
#   e.g. git stash; build; facestudy demo --out /tmp/before; git stash pop; build;
#        facestudy demo --out /tmp/after; scripts/compare_demo.sh /tmp/before /tmp/after
set -euo pipefail
if [ $# -ne 2 ] || [ ! -f "$1/results.json" ] || [ ! -f "$2/results.json" ]; then
  echo "usage: compare_demo.sh BEFORE AFTER (two folders written by facestudy demo)" >&2
  exit 2
fi
exec python3 - "$1" "$2" <<'PY'
import filecmp, json, math, os, sys

before, after = sys.argv[1], sys.argv[2]
differ, compared, added = [], 0, []

def values(a, b, where):
    """The places where two JSON values differ (numbers to 1e-12 relative)."""
    if isinstance(a, dict) and isinstance(b, dict):
        out = [f"{where}/{k}: only in before" for k in sorted(set(a) - set(b))]
        added.extend(f"{where}/{k}" for k in sorted(set(b) - set(a)))
        for k in sorted(set(a) & set(b)):
            out += values(a[k], b[k], f"{where}/{k}")
        return out
    if isinstance(a, list) and isinstance(b, list):
        if len(a) != len(b):
            return [f"{where}: {len(a)} items before, {len(b)} after"]
        return [d for i, (x, y) in enumerate(zip(a, b)) for d in values(x, y, f"{where}[{i}]")]
    if isinstance(a, (int, float)) and isinstance(b, (int, float)) and not isinstance(a, bool):
        same = (math.isnan(a) and math.isnan(b)) or a == b or abs(a - b) <= 1e-12 * max(abs(a), abs(b))
        return [] if same else [f"{where}: {a!r} before, {b!r} after"]
    return [] if a == b else [f"{where}: {a!r} before, {b!r} after"]

compared += 1
for d in values(json.load(open(f"{before}/results.json")), json.load(open(f"{after}/results.json")), "results.json"):
    differ.append(d)

def files(root, sub):
    top = os.path.join(root, sub)
    for d, _, names in os.walk(top):
        for n in names:
            yield os.path.relpath(os.path.join(d, n), root)

for sub in ("export", "stimuli", "actors"):
    a, b = set(files(before, sub)), set(files(after, sub))
    for f in sorted(a ^ b):
        differ.append(f"{f}: only in {'before' if f in a else 'after'}")
    for f in sorted(a & b):
        compared += 1
        if not filecmp.cmp(os.path.join(before, f), os.path.join(after, f), shallow=False):
            differ.append(f"{f}: the bytes differ")
for f in sorted(os.listdir(before)):
    if f.endswith(".csv"):
        compared += 1
        if not os.path.exists(os.path.join(after, f)):
            differ.append(f"{f}: only in before")
        elif not filecmp.cmp(os.path.join(before, f), os.path.join(after, f), shallow=False):
            differ.append(f"{f}: the bytes differ")
for d in differ[:50]:
    print(d)
if len(differ) > 50:
    print(f"... and {len(differ) - 50} more")
for k in added:
    print(f"new in after (not a difference): {k}")
print(f"compare_demo: {compared} files compared, {len(differ)} differ, {len(added)} new keys in results.json")
sys.exit(1 if differ else 0)
PY
