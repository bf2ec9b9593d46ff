"""Corpus cases: talking-head methods' vertex sequences (`stimuli sequences`) and the
sound beside them (a .npy that is truncated, of integers, holding NaN or of another vertex
count than the template; a method without an utterance; a WAV that is not audio), and
tables of ratings (`analyze --ratings`)."""

import math
import os
import struct

from corpus_case import Case, text_file

# A tetrahedron, in metres as FLAME's template is.
TEMPLATE = ("v 0 0 0\nv 0.1 0 0\nv 0 0.1 0\nv 0 0 0.1\n"
            "f 1 2 3\nf 1 2 4\nf 1 3 4\nf 2 3 4\n")


def npy(values, shape, descr="<f4"):
    """The bytes of a version 1.0 .npy file of `values` in C order."""
    header = "{'descr': '%s', 'fortran_order': False, 'shape': (%s), }" % (
        descr, ", ".join(str(s) for s in shape) + ("," if len(shape) == 1 else ""))
    header += " " * (63 - (10 + len(header)) % 64) + "\n"
    fmt = {"<f4": "f", "<f8": "d", "<i8": "q"}[descr]
    data = struct.pack("<%d%s" % (len(values), fmt), *values)
    return b"\x93NUMPY\x01\x00" + struct.pack("<H", len(header)) + header.encode() + data


def frames(t=10, v=4):
    out = []
    for f in range(t):
        for i in range(v):
            out += [0.1 * (i == 1), 0.1 * (i == 2) + 0.001 * f, 0.1 * (i == 3)]
    return out


def sequences(change):
    """Two methods of one utterance on the tetrahedron, `change(folder)` breaking one."""
    def make(world, folder):
        seq = os.path.join(folder, "seq")
        for method in ("ours", "truth"):
            text_file(seq, os.path.join(method, "hello.npy"), npy(frames(), (10, 4, 3)), "wb")
        template = text_file(folder, "head.obj", TEMPLATE)
        change(seq)
        return ["stimuli", "sequences", seq, "--template", template, "--fps", "30",
                "--out", os.path.join(folder, "set"), "--quiet"]
    return make


def put(name, data):
    return lambda seq: text_file(seq, name, data, "wb")


def cases():
    good = npy(frames(), (10, 4, 3))
    nan = frames()
    nan[17] = math.nan
    return [
        Case("sequences: a truncated .npy", sequences(put("ours/hello.npy", good[:-7])),
             r"ours/hello\.npy: .*needs \d+ bytes of data"),
        Case("sequences: a .npy of integers",
             sequences(put("ours/hello.npy", npy([0] * 120, (10, 4, 3), "<i8"))),
             r"ours/hello\.npy: .*integers"),
        Case("sequences: a .npy holding NaN", sequences(put("ours/hello.npy", npy(nan, (10, 4, 3)))),
             r"ours/hello\.npy: .*NaN"),
        Case("sequences: another vertex count than the template's",
             sequences(put("ours/hello.npy", npy(frames(10, 5), (10, 5, 3)))),
             r"ours/hello\.npy: holds 5 vertices per frame"),
        Case("sequences: a method without the utterance",
             sequences(put("other/bye.npy", good)), r"has no (hello|bye)\.npy"),
        Case("sequences: a WAV that is not audio", sequences(put("hello.wav", b"RIFF0000WAVEjunk")),
             r"hello\.wav: "),
    ]


def ratings(text, needle, name):
    """`analyze --ratings` on a broken table."""
    def make(world, folder):
        return ["analyze", "--ratings", text_file(folder, "ratings.csv", text),
                "--out", os.path.join(folder, "out")]
    return Case("ratings: " + name, make, needle)


def ratings_cases():
    return [
        ratings("participant,item,rating\na,x,3\n", r"ratings\.csv:1: missing columns: condition",
                "a missing column"),
        ratings("participant,item,condition,rating\na,x,one,good\nb,x,two,3\n",
                r"ratings\.csv:2: rating 'good' is not a number", "a rating that is no number"),
        ratings("participant,item,condition,rating\na,x,one,3\nb,x,one,4\n",
                r"ratings\.csv:1: rates one condition only", "one condition"),
    ]
