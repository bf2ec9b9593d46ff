#!/usr/bin/env python3
"""compare_marker_csv.py A.csv B.csv [tol_mm]: exit 0 when two marker CSVs have the same
header, the same rows, the same empty (missing) cells and coordinates within tol_mm."""
import sys

a = open(sys.argv[1]).read().splitlines()
b = open(sys.argv[2]).read().splitlines()
tol = float(sys.argv[3]) if len(sys.argv) > 3 else 1e-3
if a[0] != b[0]:
    sys.exit("headers differ:\n%s\n%s" % (a[0][:200], b[0][:200]))
if len(a) != len(b):
    sys.exit("row counts differ: %d vs %d" % (len(a) - 1, len(b) - 1))
worst = 0.0
for i, (ra, rb) in enumerate(zip(a[1:], b[1:]), start=2):
    fa, fb = ra.split(","), rb.split(",")
    if len(fa) != len(fb):
        sys.exit("line %d: %d vs %d fields" % (i, len(fa), len(fb)))
    for j, (x, y) in enumerate(zip(fa, fb)):
        if (x == "") != (y == ""):
            sys.exit("line %d column %d: missing in one file only (%r vs %r)" % (i, j + 1, x, y))
        if x and j >= 2:
            worst = max(worst, abs(float(x) - float(y)))
if worst > tol:
    sys.exit("coordinates differ by up to %g mm (tolerance %g)" % (worst, tol))
print("same: %d rows, largest difference %.2g mm" % (len(a) - 1, worst))
