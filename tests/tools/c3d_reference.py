#!/usr/bin/env python3
"""An independent C3D reader (Python standard library only), written from the C3D
format description without looking at facestudy's C++ reader, used to cross-check it.

    c3d_reference.py FILE.c3d            -> JSON summary on stdout
    c3d_reference.py FILE.c3d --csv OUT  -> also the points as marker CSV

Supports Intel-format files (processor 84) with float or int16 point data; it
reads only as many whole frames as the file holds.
"""
import json
import struct
import sys


def parameters(data):
    start = (data[0] - 1) * 512
    if data[start + 3] != 84:
        raise SystemExit("reference reader handles Intel files only")
    pos = start + 4
    groups, params = {}, {}
    while pos + 2 <= len(data):
        nchars, ident = struct.unpack_from("<bb", data, pos)
        if nchars == 0:
            break
        n = abs(nchars)
        name = data[pos + 2:pos + 2 + n].decode("latin-1").upper()
        (offset,) = struct.unpack_from("<H", data, pos + 2 + n)
        body = pos + 4 + n
        if ident < 0:
            groups[-ident] = name
        else:
            kind, ndims = struct.unpack_from("<bB", data, body)
            dims = list(data[body + 2:body + 2 + ndims])
            count = 1
            for d in dims:
                count *= d
            at = body + 2 + ndims
            if kind == -1:
                raw = data[at:at + count]
                if len(dims) >= 2 and dims[0] > 0:
                    w = dims[0]
                    value = [raw[i * w:(i + 1) * w].decode("latin-1").rstrip(" \x00").strip() for i in range(count // w)]
                else:
                    value = [raw.decode("latin-1").rstrip(" \x00").strip()]
            elif kind == 1:
                value = list(data[at:at + count])
            elif kind == 2:
                value = list(struct.unpack_from("<%dh" % count, data, at))
            else:
                value = list(struct.unpack_from("<%df" % count, data, at))
            params[(ident, name)] = value
        if offset == 0:
            break
        pos = pos + 2 + n + offset
    return {f"{groups.get(g, g)}:{n}": v for (g, n), v in params.items()}


def read(path):
    data = open(path, "rb").read()
    p = parameters(data)
    points = p["POINT:USED"][0]
    rate = p["POINT:RATE"][0]
    scale = p["POINT:SCALE"][0]
    first, last = struct.unpack_from("<HH", data, 6)
    declared = last - first + 1
    analog_words = 0
    if "ANALOG:USED" in p and p["ANALOG:USED"][0] > 0:
        analog_words = p["ANALOG:USED"][0] * int(round(p["ANALOG:RATE"][0] / rate))
    word = 4 if scale < 0 else 2
    frame_bytes = (points * 4 + analog_words) * word
    offset = (p["POINT:DATA_START"][0] - 1) * 512
    held = (len(data) - offset) // frame_bytes
    frames = min(declared, held)
    labels = p.get("POINT:LABELS", [])
    k = 2
    while len(labels) < points and f"POINT:LABELS{k}" in p:
        labels = labels + p[f"POINT:LABELS{k}"]
        k += 1
    labels = labels[:points]
    units = p.get("POINT:UNITS", ["mm"])[0].lower()
    to_mm = {"m": 1000.0, "cm": 10.0}.get(units, 1.0)
    rows = []
    for f in range(frames):
        at = offset + f * frame_bytes
        if word == 4:
            vals = struct.unpack_from("<%df" % (points * 4), data, at)
            conv = lambda v: v * to_mm
        else:
            vals = struct.unpack_from("<%dh" % (points * 4), data, at)
            conv = lambda v: v * abs(scale) * to_mm
        row = []
        for m in range(points):
            x, y, z, r = vals[4 * m:4 * m + 4]
            row.append(None if r < 0 else (conv(x), conv(y), conv(z)))
        rows.append(row)
    return {"labels": labels, "rate_hz": rate, "frames": frames, "rows": rows}


def main():
    path = sys.argv[1]
    r = read(path)
    missing = sum(1 for row in r["rows"] for s in row if s is None)
    print(json.dumps({"labels": r["labels"], "rate_hz": r["rate_hz"], "frames": r["frames"],
                      "markers": len(r["labels"]), "missing": missing}))
    if "--csv" in sys.argv:
        out = open(sys.argv[sys.argv.index("--csv") + 1], "w")
        head = ["frame", "time_s"] + [f"{l}_{a}" for l in r["labels"] for a in "xyz"]
        out.write(",".join(head) + "\n")
        for f, row in enumerate(r["rows"]):
            cells = [str(f), "%.6f" % (f / r["rate_hz"])]
            for s in row:
                cells += ["", "", ""] if s is None else ["%.6f" % v for v in s]
            out.write(",".join(cells) + "\n")


if __name__ == "__main__":
    main()
