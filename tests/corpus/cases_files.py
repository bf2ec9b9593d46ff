"""Corpus cases: marker files (C3D, TRC, CSV), OBJ folders, glTF faces, the basis."""

import base64
import json
import os
import shutil
import struct

from corpus_case import Case, set_field, text_file

SHARED_C3D = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "..",
                          "shared", "data", "c3d")


def read(path):
    with open(path, "rb") as f:
        return f.read()


def convert(name, make_input, needle, out_ext=".csv"):
    """`facestudy convert IN OUT`: the input broken, the output aimed into the case."""
    def make(world, folder):
        src = make_input(world, folder)
        return ["convert", src, os.path.join(folder, "out" + out_ext)]
    return Case("convert: " + name, make, needle)


def c3d_bytes(change):
    def make(world, folder):
        data = bytearray(read(world.take_c3d))
        change(data)
        return text_file(folder, "t.c3d", bytes(data), "wb")
    return make


def put(fmt, at, value):
    return lambda d: d.__setitem__(slice(at, at + struct.calcsize(fmt)), struct.pack(fmt, value))


def both(header, name, fmt, value):
    """The header word and the parameter `name` set alike."""
    def f(data):
        put(*header)(data)
        param(data, name, fmt, value)
    return f


def param(data, name, fmt, value):
    """Sets the scalar value of the first parameter called `name` (a record: name length,
    group id, name, 2-byte offset, type, 0 dimensions, then the value)."""
    at = 0
    while True:
        at = data.index(name, at + 1)
        if data[at - 2] == len(name) and data[at + len(name) + 3] == 0:
            break
    v = at + len(name) + 4
    data[v:v + struct.calcsize(fmt)] = struct.pack(fmt, value)


C3D_CASES = [
    ("truncated at 100 bytes", lambda d: d.__delitem__(slice(100, None)), r"t\.c3d: "),
    ("truncated at 600 bytes", lambda d: d.__delitem__(slice(600, None)), r"t\.c3d: "),
    ("empty", lambda d: d.__delitem__(slice(0, None)), r"t\.c3d: "),
    ("wrong magic", put("<B", 1, 0x51), r"t\.c3d: .*not a C3D file"),
    ("parameter block 0", put("<B", 0, 0), r"t\.c3d: "),
    ("parameter block past the end", put("<B", 0, 250), r"t\.c3d: "),
    # The parameters are authoritative (the header disagreeing is only a warning, as real
    # files do): these break both.
    ("rate zero", both(("<f", 20, 0.0), b"RATE", "<f", 0.0), r"t\.c3d: .*rate is not positive"),
    ("rate NaN", both(("<f", 20, float("nan")), b"RATE", "<f", float("nan")),
     r"t\.c3d: .*rate is not positive"),
    ("scale NaN", both(("<f", 12, float("nan")), b"SCALE", "<f", float("nan")),
     r"t\.c3d: .*SCALE"),
    ("scale zero", both(("<f", 12, 0.0), b"SCALE", "<f", 0.0), r"t\.c3d: .*SCALE"),
    ("points 65535", both(("<H", 2, 65535), b"USED", "<h", -1), r"t\.c3d: "),
    ("data past the end", both(("<H", 16, 30000), b"DATA_START", "<h", 30000),
     r"t\.c3d: .*truncated"),
    ("parameter name of raw bytes", lambda d: unreadable_parameter(d),
     r"t\.c3d: a parameter with an unreadable name \(byte \d+\): unknown data type 7$"),
]


def unreadable_parameter(data):
    """POINT:LABELS renamed to raw bytes (high bytes, an escape) and given type 7."""
    at = data.index(b"LABELS")
    data[at:at + 6] = b"\xff\xfe\x1b\x80\x9b["
    data[at + 6 + 2] = 7


def trc_text(change):
    def make(world, folder):
        lines = read(world.trc).decode().split("\n")
        return text_file(folder, "t.trc", change(lines))
    return make


def trc_field(row, col, value):
    return set_field(row, col, value, "\t")


def trc_dup_label(lines):
    fields = lines[3].split("\t")
    fields[5] = fields[2]  # the second marker takes the first one's label
    lines[3] = "\t".join(fields)
    return "\n".join(lines)


TRC_CASES = [
    ("NaN sample", trc_field(7, 4, "nan"), r"t\.trc:8: .*NaN"),
    ("text sample", trc_field(7, 4, "abc"), r"t\.trc:8: "),
    ("infinite sample", trc_field(7, 4, "inf"), r"t\.trc:8: "),
    ("short row", lambda l: "\n".join(l[:7] + ["1\t0\t1.0"] + l[8:]), r"t\.trc:8: "),
    ("duplicate label", trc_dup_label, r"t\.trc:4: .*FH0"),
    ("rate zero", trc_field(2, 0, "0"), r"t\.trc:3: "),
    ("rate text", trc_field(2, 0, "fast"), r"t\.trc:3: "),
    ("marker count wrong", trc_field(2, 3, "999"), r"t\.trc:\d+: "),
    ("unit unknown", trc_field(2, 4, "furlongs"), r"t\.trc:3: .*furlongs"),
    # Found by fuzz_trc: numbers that do not fit an int (undefined behaviour when cast).
    ("frame count 2e99", trc_field(2, 2, "2e99"), r"t\.trc:3: NumFrames: '2e99' is not a whole"),
    ("marker count 7e127", trc_field(2, 3, "7e127"), r"t\.trc:3: NumMarkers"),
    ("frame number 2e118", trc_field(6, 0, "2e118"), r"t\.trc:7: Frame#"),
    ("header only", lambda l: "\n".join(l[:5]), r"t\.trc: .*no frames"),
    ("empty", lambda l: "", r"t\.trc"),
    ("binary", lambda l: "\x00\x01\x02\x03", r"t\.trc"),
]


def csv_text(change):
    def make(world, folder):
        lines = read(world.csv).decode().split("\n")
        return text_file(folder, "t.csv", change(lines))
    return make


def csv_field(row, col, value):
    return set_field(row, col, value, ",")


CSV_CASES = [
    ("duplicate label", lambda l: "\n".join(
        [l[0].replace("FHM_x,FHM_y,FHM_z", "FH0_x,FH0_y,FH0_z", 1)] + l[1:]),
     r"t\.csv:1: .*FH0"),
    ("ragged row", lambda l: "\n".join(l[:3] + [l[3] + ",1.0"] + l[4:]), r"t\.csv:4: "),
    ("text sample", csv_field(2, 5, "abc"), r"t\.csv:3: "),
    ("NaN sample", csv_field(2, 5, "nan"), r"t\.csv:3: "),
    ("no frame column", lambda l: "\n".join(
        [l[0].replace("frame,", "frem,", 1)] + l[1:]), r"t\.csv:1: "),
    ("header only", lambda l: l[0] + "\n", r"t\.csv"),
    ("empty", lambda l: "", r"t\.csv"),
    ("label without axis", lambda l: "\n".join([l[0].replace("FH0_x", "FH0", 1)] + l[1:]),
     r"t\.csv:1: "),
    ("time going back", csv_field(3, 1, "-5"), r"t\.csv:\d+: "),
    ("frame number jumps", csv_field(3, 0, "7"), r"t\.csv:4: frame 7 follows frame 1: rows must"),
    ("frame number text", csv_field(3, 0, "two"), r"t\.csv:4: frame"),
]


# Files that are good enough to read, with a warning each (exit 0).
C3D_WARNINGS = [
    ("header rate NaN", put("<f", 20, float("nan")), r"warning: .*header says rate nan"),
    ("header rate zero", put("<f", 20, 0.0), r"warning: .*header says rate 0"),
    ("header rate -30", put("<f", 20, -30.0), r"warning: .*header says rate -30"),
]


def marker_cases():
    out = [convert("C3D " + n, c3d_bytes(c), nd) for n, c, nd in C3D_CASES]
    for n, c, nd in C3D_WARNINGS:
        case = convert("C3D " + n, c3d_bytes(c), nd)
        case.valid = True
        out.append(case)
    out += [convert("TRC " + n, trc_text(c), nd) for n, c, nd in TRC_CASES]
    out += [convert("CSV " + n, csv_text(c), nd) for n, c, nd in CSV_CASES]
    out.append(convert("missing input", lambda w, f: os.path.join(f, "nope.c3d"),
                       r"nope\.c3d: cannot be opened"))
    out.append(convert("unknown output extension", lambda w, f: w.csv, r"out\.xyz: ", ".xyz"))
    if not os.path.isdir(SHARED_C3D):
        out.append(Case("convert: shared vendor C3D files cut", lambda w, f: [], "",
                        skip_reason="../shared/data/c3d is absent"))
    for vendor in sorted(os.listdir(SHARED_C3D)) if os.path.isdir(SHARED_C3D) else []:
        if not vendor.lower().endswith(".c3d"):
            continue

        def cut(world, folder, vendor=vendor):
            data = read(os.path.join(SHARED_C3D, vendor))
            return text_file(folder, "v.c3d", data[:700], "wb")
        out.append(convert("shared %s cut in its parameters" % vendor, cut, r"v\.c3d: "))
    return out


def obj_folder(change):
    """A tiny OBJ folder (a quad and one shape), broken by `change`."""
    def make(world, folder):
        d = os.path.join(folder, "scan")
        neutral = "v 0 0 0\nv 100 0 0\nv 100 120 0\nv 0 120 0\nf 1 2 3\nf 1 3 4\n"
        text_file(d, "neutral.obj", neutral)
        text_file(d, "AU12.obj", neutral.replace("v 100 120 0", "v 100 125 0"))
        change(d)
        return ["inspect", d]
    return make


def edit(name, text):
    return lambda d: text_file(d, name, text)


OBJ_CASES = [
    ("no neutral", lambda d: os.remove(os.path.join(d, "neutral.obj")), r"scan: has no neutral"),
    ("neutral without triangles", edit("neutral.obj", "v 0 0 0\nv 1 0 0\n"),
     r"neutral\.obj: no faces"),
    ("empty neutral", edit("neutral.obj", ""), r"neutral\.obj: no vertices"),
    ("no shapes", lambda d: os.remove(os.path.join(d, "AU12.obj")), r"scan: no AU shape files"),
    ("index past the end", edit("AU12.obj", "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 9\nf 1 3 4\n"),
     r"AU12\.obj:5: "),
    ("index 5e53", edit("neutral.obj", "v 0 0 0\nv 1 0 0\nv 1 1 0\nf 1 2 5e53\n"),
     r"neutral\.obj:4: .*not a whole number"),
    ("index zero", edit("neutral.obj", "v 0 0 0\nv 1 0 0\nv 1 1 0\nf 0 1 2\n"), r"neutral\.obj:4: "),
    ("two-vertex face", edit("neutral.obj", "v 0 0 0\nv 1 0 0\nf 1 2\n"), r"neutral\.obj:3: "),
    ("NaN vertex", edit("neutral.obj", "v nan 0 0\nv 1 0 0\nv 1 1 0\nf 1 2 3\n"), r"neutral\.obj:1: "),
    ("text vertex", edit("neutral.obj", "v a b c\n"), r"neutral\.obj:1: "),
    ("fewer vertices", edit("AU12.obj", "v 0 0 0\nv 100 0 0\nv 100 120 0\nf 1 2 3\n"),
     r"AU12\.obj: .*vertices, but neutral\.obj has"),
    ("other triangles", edit("AU12.obj",
                             "v 0 0 0\nv 100 0 0\nv 100 120 0\nv 0 120 0\nf 1 2 4\nf 1 3 4\n"),
     r"AU12\.obj: triangle 1 connects other vertices"),
    ("two files for one AU", lambda d: shutil.copy(os.path.join(d, "AU12.obj"),
                                                  os.path.join(d, "au12.obj")),
     r"a second file for AU12"),
]


def gltf_doc(change):
    """A .gltf quad with one AU12 target (metres), broken by `change(doc, bin)`."""
    def make(world, folder):
        pos = struct.pack("<12f", -0.1, -0.1, 0, 0.1, -0.1, 0, 0.1, 0.1, 0, -0.1, 0.1, 0)
        tgt = struct.pack("<12f", 0, 0, 0, 0, 0, 0, 0, 0.01, 0, 0, 0, 0)
        idx = struct.pack("<6H", 0, 1, 2, 0, 2, 3) + b"\0\0"
        binary = bytearray(pos + tgt + idx)
        doc = {"asset": {"version": "2.0"},
               "bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": 48},
                               {"buffer": 0, "byteOffset": 48, "byteLength": 48},
                               {"buffer": 0, "byteOffset": 96, "byteLength": 12}],
               "accessors": [{"bufferView": 0, "componentType": 5126, "count": 4, "type": "VEC3"},
                             {"bufferView": 1, "componentType": 5126, "count": 4, "type": "VEC3"},
                             {"bufferView": 2, "componentType": 5123, "count": 6,
                              "type": "SCALAR"}],
               "meshes": [{"primitives": [{"attributes": {"POSITION": 0}, "indices": 2,
                                           "targets": [{"POSITION": 1}]}],
                           "extras": {"targetNames": ["AU12"]}}],
               "nodes": [{"mesh": 0}]}
        uri = change(doc, binary, folder)
        if uri is None:
            uri = "data:application/octet-stream;base64," + base64.b64encode(bytes(binary)).decode()
        doc.setdefault("buffers", [{"byteLength": len(binary), "uri": uri}])
        return ["inspect", text_file(folder, "face.gltf", json.dumps(doc))]
    return make


def g(fn):
    def change(doc, binary, folder):
        fn(doc)
    return change


GLTF_CASES = [
    ("no targets", g(lambda d: d["meshes"][0]["primitives"][0].pop("targets")),
     r"no mesh has morph targets"),
    ("names map to no AU", g(lambda d: d["meshes"][0]["extras"].update(targetNames=["smirk"])),
     r"no morph target maps to an AU.*smirk"),
    ("no names", g(lambda d: d["meshes"][0].pop("extras")), r"have no names"),
    ("target vertex count", g(lambda d: d["accessors"][1].update(count=3)),
     r"3 vertices, but the primitive has 4"),
    ("lines", g(lambda d: d["meshes"][0]["primitives"][0].update(mode=1)), r"not a triangle list"),
    ("accessor past the view", g(lambda d: d["accessors"][0].update(count=400)), r"runs past"),
    ("view past the buffer", g(lambda d: d["bufferViews"][0].update(byteLength=4800)),
     r"runs past the end of buffer"),
    ("index past the vertices", g(lambda d: d["accessors"][2].update(bufferView=0)),
     r"an index past|runs past"),
    ("accessor count huge", g(lambda d: d["accessors"][0].update(count=2 ** 40)),
     r"over the limit"),
    ("buffer traversal", lambda d, b, f: "../../../etc/passwd", r"leads outside the folder"),
    ("buffer absolute", lambda d, b, f: "/etc/passwd", r"is not relative"),
    ("buffer URL", lambda d, b, f: "http://example.com/x.bin", r"not a plain relative"),
    ("buffer base64 broken", lambda d, b, f: "data:application/octet-stream;base64,@@@@",
     r"broken base64"),
    ("buffer file missing", lambda d, b, f: "nope.bin", r"is not a file"),
    ("byteLength wrong type", g(lambda d: d.update(buffers=[{"byteLength": "x", "uri": "a.bin"}])),
     r"byteLength"),
    ("version 1", g(lambda d: d["asset"].update(version="1.0")), r"not a glTF 2"),
    ("centimetres", g(lambda d: d["nodes"][0].update(scale=[100, 100, 100])),
     r"read as cm it would be 200 mm"),
    ("two AU12", g(lambda d: (d["meshes"][0]["primitives"][0]["targets"].append({"POSITION": 1}),
                             d["meshes"][0]["extras"].update(targetNames=["AU12", "au12"]))),
     r"two morph targets are AU12"),
]


def model_cases():
    out = [Case("obj: " + n, obj_folder(c), nd) for n, c, nd in OBJ_CASES]
    out += [Case("gltf: " + n, gltf_doc(c), nd) for n, c, nd in GLTF_CASES]
    out.append(Case("gltf: not JSON", lambda w, f: ["inspect", text_file(f, "x.gltf", "{")],
                    r"x\.gltf: JSON: is not valid JSON"))
    out.append(Case("gltf: GLB cut", lambda w, f: ["inspect", text_file(
        f, "x.glb", b"glTF\x02\x00\x00\x00\x40\x00\x00\x00", "wb")], r"x\.glb: .*shorter"))
    out.append(Case("gltf: convert into a file", lambda w, f: [
        "convert", gltf_doc(lambda d, b, fo: None)(w, f)[1], text_file(f, "taken", "mine")],
        r"taken: exists and is not a folder"))
    return out


def basis_case(name, change, needle):
    """`solve` with a basis folder of CSV recordings, one of them broken."""
    def make(world, folder):
        b = os.path.join(folder, "basis")
        src = os.path.join(world.actors, "mocap", "basis")
        os.makedirs(b)
        for f in ("AU01.c3d", "AU12.c3d", "AU45.c3d"):
            os.symlink(os.path.join(src, f), os.path.join(b, f))
        change(world, b)
        return ["solve", "--basis", b, "--take", world.take_c3d, "--out",
                os.path.join(folder, "w.csv")]
    return Case("basis: " + name, make, needle)


def still_recording(world, b):
    """AU12 as a recording in which nothing moves: its first frame, repeated."""
    os.remove(os.path.join(b, "AU12.c3d"))
    lines = read(world.csv).decode().split("\n")
    first = lines[1].split(",")
    rows = [lines[0]] + [",".join([str(i), "%.6f" % (i / 120)] + first[2:]) for i in range(120)]
    text_file(b, "AU12.csv", "\n".join(rows) + "\n")


def basis_cases():
    return [
        basis_case("a recording without motion", still_recording, r"AU12\.csv: .*no motion"),
        basis_case("empty recording", lambda w, b: text_file(b, "AU04.csv", ""), r"AU04\.csv"),
        basis_case("two files for AU01", lambda w, b: shutil.copy(
            w.csv, os.path.join(b, "au01.csv")), r"AU01"),
    ]


def actors_with_ground_truth(change, needle, name):
    """`stimuli --actors` on the built-in data set whose ground_truth.json is changed
    (the scan and mocap folders linked, not copied)."""
    def make(world, folder):
        a = os.path.join(folder, "actors")
        os.makedirs(a)
        for sub in ("scan", "mocap"):
            os.symlink(os.path.join(world.actors, sub), os.path.join(a, sub))
        gt = json.load(open(os.path.join(world.actors, "ground_truth.json")))
        change(gt)
        text_file(a, "ground_truth.json", json.dumps(gt))
        return ["stimuli", "--actors", a, "--out", os.path.join(folder, "set"), "--quiet"]
    return Case("ground truth: " + name, make, needle)


def first_take(gt):
    return next(r for r in gt["recordings"] if r["kind"] == "complex")


def ground_truth_cases():
    return [
        actors_with_ground_truth(lambda g: first_take(g).update(name="../../x"),
                                 r"ground_truth\.json: expression name '\.\./\.\./x'", "name traversal"),
        actors_with_ground_truth(lambda g: first_take(g).update(name="a\nb"),
                                 r"expression name 'a\\x0ab'", "name newline"),
        actors_with_ground_truth(lambda g: first_take(g).update(frames=-3),
                                 r"ground_truth\.json: .*frames", "frames negative"),
        actors_with_ground_truth(lambda g: first_take(g).update(kind="other"),
                                 r"ground_truth\.json: .*kind", "kind unknown"),
    ]


def cases():
    return marker_cases() + model_cases() + basis_cases() + ground_truth_cases()
