#!/usr/bin/env python3
"""Write a vertex sequence (.npy, float32, shape (T, V, 3)) on an OBJ's vertices: the
vertices below the mouth move down and back by AMPLITUDE_MM x sin(2 pi t / 0.5 s), a
jaw that opens twice a second. For benchmarks and demonstrations of
`facestudy stimuli sequences` (no NumPy needed).
  scripts/obj_to_sequence.py MESH.obj OUT.npy FRAMES FPS [AMPLITUDE_MM=8]"""
import math
import struct
import sys


def main():
    obj, out, frames, fps = sys.argv[1], sys.argv[2], int(sys.argv[3]), float(sys.argv[4])
    amp = float(sys.argv[5]) if len(sys.argv) > 5 else 8.0
    v = []
    with open(obj) as f:
        for line in f:
            if line.startswith("v "):
                v.append(tuple(float(x) for x in line.split()[1:4]))
    if not v:
        sys.exit(f"{obj}: no vertices")
    ys = sorted(p[1] for p in v)
    chin = ys[len(ys) // 4]  # the lowest quarter of the vertices opens
    header = "{'descr': '<f4', 'fortran_order': False, 'shape': (%d, %d, 3), }" % (frames, len(v))
    header += " " * (63 - (10 + len(header)) % 64) + "\n"
    with open(out, "wb") as f:
        f.write(b"\x93NUMPY\x01\x00" + struct.pack("<H", len(header)) + header.encode())
        for t in range(frames):
            s = amp * max(0.0, math.sin(2 * math.pi * t / fps / 0.5))
            row = []
            for x, y, z in v:
                w = min(1.0, (chin - y) / 20.0) if y < chin else 0.0
                row += (x, y - s * w, z - 0.3 * s * w)
            f.write(struct.pack("<%df" % len(row), *row))


if __name__ == "__main__":
    main()
