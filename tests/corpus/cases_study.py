"""Corpus cases: the study store, exported tables, output folders and a full disk."""

import os
import shutil
import sqlite3
import subprocess
import time

import fixtures

from corpus_case import Case, set_field, text_file


def study_copy(world, folder, sql=None, raw=None):
    """The fixture's study copied into the case, then changed by `sql` or replaced by
    `raw` bytes."""
    d = os.path.join(folder, "study")
    shutil.copytree(world.study, d)
    db_path = os.path.join(d, "study.sqlite")
    db = sqlite3.connect(db_path)  # everything in the main file, none in a -wal
    db.execute("PRAGMA wal_checkpoint(TRUNCATE)")
    db.execute("PRAGMA journal_mode=DELETE")
    db.close()
    if sql:
        db = sqlite3.connect(db_path)
        db.executescript(sql)
        db.commit()
        db.close()
    if raw is not None:
        with open(db_path, "rb") as f:
            old = f.read()
        with open(db_path, "wb") as f:
            f.write(raw(old) if callable(raw) else raw)
    for suffix in ("-wal", "-shm"):
        if os.path.exists(db_path + suffix):
            os.remove(db_path + suffix)
    return d


def damage(data):
    data = bytearray(data)
    for i in range(4096, 4096 + 700):
        data[i] = 0xA5
    return bytes(data)


STORES = [
    ("empty file", dict(raw=b""), r"study\.sqlite: is empty"),
    ("text file", dict(raw=b"not a database\n" * 300), r"study\.sqlite: is not a database"),
    ("damaged page", dict(raw=damage), r"study\.sqlite: is damaged .*restore"),
    ("cut in half", dict(raw=lambda d: d[: len(d) // 2]), r"study\.sqlite: "),
    ("foreign database", dict(sql="DROP TABLE schema_version;"),
     r"study\.sqlite: is an SQLite database of another program"),
    ("newer schema", dict(sql="UPDATE schema_version SET version = 99;"),
     r"study\.sqlite: has schema version 99"),
    ("participant traversal", dict(sql="UPDATE participants SET id = '../../../tmp/x/PID' "
                                    "WHERE rowid = (SELECT min(rowid) FROM participants);"),
     r"participant id '\.\./\.\./\.\./tmp/x/PID'"),
    ("study name traversal", dict(sql="UPDATE study SET value = '../../evil' WHERE key = 'name';"),
     r"study name '\.\./\.\./evil'"),
    # Damaged tables and rows: refused naming the table and the row, never read as data
    # (export, analyze) nor repaired (simulate).
    ("no responses table", dict(sql="DROP TABLE responses;"),
     r"study\.sqlite: table responses: is missing: the database is damaged"),
    ("chose_a 7", dict(sql="UPDATE responses SET chose_a = 7 WHERE rowid = 3;"),
     r"study\.sqlite: table responses, row 3 \(participant 'S\d+', trial \d+\): chose_a is 7"),
    ("reaction time -1", dict(sql="UPDATE responses SET rt_s = -1 WHERE rowid = 4;"),
     r"study\.sqlite: table responses, row 4 .*: rt_s is -1\.0, not a reaction time"),
    ("reaction time abc", dict(sql="UPDATE responses SET rt_s = 'abc' WHERE rowid = 5;"),
     r"study\.sqlite: table responses, row 5 .*: rt_s is 'abc'"),
    ("response without its planned trial", dict(
        sql="PRAGMA foreign_keys = OFF; DELETE FROM planned_trials WHERE rowid = 2;"),
     r"study\.sqlite: table responses, row \d+ .*: answers a trial that is not planned"),
]


def store_cases():
    out = []
    for name, kw, needle in STORES:
        def export(world, folder, kw=kw):
            return ["export", "--study", study_copy(world, folder, **kw), "--out",
                    os.path.join(folder, "out")]

        def analyze(world, folder, kw=kw):
            return ["analyze", "--study", study_copy(world, folder, **kw), "--out",
                    os.path.join(folder, "out")]

        def simulate(world, folder, kw=kw):
            return ["simulate", "--protocol", world.protocol, "--stimuli", world.set, "--study",
                    study_copy(world, folder, **kw), "--participants", "6"]
        out.append(Case("store export: " + name, export, needle))
        if "traversal" not in name:
            out.append(Case("store analyze: " + name, analyze, needle))
            if name != "empty file":  # a writer may start a study in an empty file
                out.append(Case("store simulate: " + name, simulate, needle))
    out.append(Case("store export: no study.sqlite", lambda w, f: [
        "export", "--study", f, "--out", os.path.join(f, "out")], r"has no study\.sqlite"))
    # What the export alone reads: answers a TSV cannot hold, the recorded design and
    # questionnaire (simulate records them anew).
    for name, sql, needle in [
        ("an answer with a tab", "UPDATE answers SET value = 'a' || char(9) || 'b' WHERE rowid = 1;",
         r"study\.sqlite: participant S\d+'s answer to '\w+' holds a tab or a line break"),
        ("a damaged design", "UPDATE study SET value = '{\"kind\": 3}' WHERE key = 'design';",
         r"study\.sqlite: design\.kind: is a number, not a string"),
        ("a damaged questionnaire", "UPDATE study SET value = '[{}]' WHERE key = 'questionnaire';",
         r"study\.sqlite: the recorded questionnaire is damaged"),
    ]:
        out.append(Case("store export: " + name, lambda w, f, sql=sql: [
            "export", "--study", study_copy(w, f, sql=sql), "--out", os.path.join(f, "out")],
            needle))
    return out


def trials_case(name, change, needle):
    def make(world, folder):
        lines = open(world.trials).read().split("\n")
        t = text_file(folder, "trials.csv", change(lines))
        return ["analyze", "--trials", t, "--out", os.path.join(folder, "out")]
    return Case("trials.csv: " + name, make, needle)


def field(row, col, value):
    return set_field(row, col, value, ",")


def column_of(lines, name):
    return lines[0].split(",").index(name)


TRIALS = [
    ("duplicate row", lambda l: "\n".join(l[:3] + [l[2]] + l[3:]), r"trials\.csv:4: .*line 3"),
    ("missing column", lambda l: "\n".join(
        ",".join(c for k, c in enumerate(r.split(",")) if k != column_of(l, "chose_a"))
        for r in l), r"trials\.csv:1: .*chose_a"),
    ("chose_a 2", lambda l: field(1, column_of(l, "chose_a"), "2")(l), r"trials\.csv:2: "),
    ("chose_a text", lambda l: field(1, column_of(l, "chose_a"), "yes")(l), r"trials\.csv:2: "),
    ("block text", lambda l: field(1, column_of(l, "block"), "first")(l), r"trials\.csv:2: "),
    ("ragged row", lambda l: "\n".join(l[:2] + [l[2] + ",extra"] + l[3:]), r"trials\.csv:3: "),
    ("header only", lambda l: l[0] + "\n", r"trials\.csv"),
    ("empty", lambda l: "", r"trials\.csv"),
    ("binary", lambda l: "\x00\x01\x02", r"trials\.csv"),
    ("participant control", lambda l: field(1, column_of(l, "participant"), "S0\x011")(l),
     r"trials\.csv:2: "),
]


def output_cases():
    def user_folder(folder):
        d = os.path.join(folder, "mine")
        text_file(d, "thesis.tex", "three years of work")
        return d
    return [
        Case("output: export over a user's folder", lambda w, f: [
            "export", "--study", study_copy(w, f), "--out", user_folder(f)],
            r"mine: exists and is not an earlier output"),
        Case("output: analyze over a user's folder", lambda w, f: [
            "analyze", "--trials", w.trials, "--out", user_folder(f)],
            r"mine: exists and is not an earlier output"),
        Case("output: power over a user's folder", lambda w, f: [
            "power", "--protocol", w.protocol, "--stimuli", w.set, "--participants", "4:6:2",
            "--simulations", "2", "--out", user_folder(f)],
            r"mine: exists and is not an earlier output"),
        Case("output: export into a file", lambda w, f: [
            "export", "--study", study_copy(w, f), "--out", text_file(f, "file", "x")],
            r"file: exists and is not a folder"),
        Case("output: analyze under a file", lambda w, f: [
            "analyze", "--trials", w.trials, "--out", os.path.join(text_file(f, "file", "x"), "a")],
            r"file"),
        Case("output: stimuli over a user's folder", lambda w, f: [
            "stimuli", "--actors", w.actors, "--out", user_folder(f)],
            r"mine: exists and is not an earlier output"),
    ]


def mount_tmpfs(folder, kib):
    d = os.path.join(folder, "disk")
    os.makedirs(d)
    subprocess.run(["mount", "-t", "tmpfs", "-o", "size=%dk" % kib, "tmpfs", d], check=True)
    return d


def unmount(folder):
    subprocess.run(["umount", os.path.join(folder, "disk")], capture_output=True)


def disk_cases():
    return [
        Case("disk full: export", lambda w, f: [
            "export", "--study", study_copy(w, f), "--out",
            os.path.join(mount_tmpfs(f, 16), "out")], r"write failed: No space left on device",
            root_only=True, cleanup=unmount),
        Case("disk full: analyze", lambda w, f: [
            "analyze", "--trials", w.trials, "--out", os.path.join(mount_tmpfs(f, 16), "out")],
            r"No space left on device", root_only=True, cleanup=unmount),
        Case("disk full: simulate", study_on_small_disk, r"study\.sqlite: .*(full|space)",
             root_only=True, cleanup=unmount, may_change="disk/", post_check=intact),
    ] + [
        # A new study on a disk that fills while it is made, at each stage (the file, its
        # WAL, the schema, the first participants): no folder, no 0-byte file, no WAL left.
        Case("disk full: simulate into a new study, %d KiB" % kib,
             lambda w, f, kib=kib: ["simulate", "--protocol", w.protocol, "--stimuli", w.set,
                                    "--study", os.path.join(mount_tmpfs(f, kib), "new", "s"),
                                    "--participants", "400"],
             r"study\.sqlite: .*full", root_only=True, cleanup=unmount)
        for kib in (4, 8, 16, 40, 100)
    ]


def run_disk_cases():
    """`run` (a simulated participant under Xvfb) on a disk that fills: a new study leaves
    nothing, an existing one stays intact."""
    missing = [t for t in ("Xvfb", "ffmpeg") if not shutil.which(t)]
    skip = ("needs %s" % " and ".join(missing)) if missing else ""

    def case(name, study, **kw):
        x = XServer()

        def make(world, folder):
            x.start()
            return ["run", "--protocol", world.protocol, "--stimuli", movie_set(world), "--study",
                    study(world, folder), "--participant", "R1", "--simulated"]

        def cleanup(folder):
            x.stop(folder)
            unmount(folder)
        return Case("disk full: run into " + name, make, r"study\.sqlite: .*full", env=x.env,
                    cleanup=cleanup, skip_reason=skip, root_only=True, **kw)

    def existing(world, folder):
        d = os.path.join(mount_tmpfs(folder, 160), "study")
        shutil.copytree(world.study, d)
        return d
    return [case("a new study, %d KiB" % kib,
                 lambda w, f, kib=kib: os.path.join(mount_tmpfs(f, kib), "new"))
            for kib in (4, 16, 60)] + [
        case("an existing study", existing, may_change="disk/", post_check=intact)]


def study_on_small_disk(world, folder):
    """The study copied onto a tmpfs with a little room left, and simulate asked for many
    more participants than fit."""
    disk = mount_tmpfs(folder, 160)
    d = os.path.join(disk, "study")
    shutil.copytree(world.study, d)
    return ["simulate", "--protocol", world.protocol, "--stimuli", world.set, "--study", d,
            "--participants", "400"]


def intact(folder):
    db = sqlite3.connect(os.path.join(folder, "disk", "study", "study.sqlite"))
    result = db.execute("PRAGMA integrity_check").fetchone()[0]
    db.close()
    return "" if result == "ok" else "the database is damaged afterwards: " + result


class XServer:
    """An Xvfb of its own for one case (started in `make`, stopped in `cleanup`): the case's
    `env` dict gets its DISPLAY. Xvfb has no vsync, so a "vsync" policy is refused."""

    def __init__(self):
        self.env = dict(os.environ)
        self.proc = None

    def start(self):
        for n in range(110, 140):
            if not os.path.exists("/tmp/.X%d-lock" % n):
                break
        self.env["DISPLAY"] = ":%d" % n
        self.proc = subprocess.Popen(["Xvfb", ":%d" % n, "-screen", "0", "1280x1024x24"],
                                     stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        for _ in range(50):
            if os.path.exists("/tmp/.X11-unix/X%d" % n):
                break
            time.sleep(0.1)

    def stop(self, folder):
        if self.proc:
            self.proc.terminate()
            self.proc.wait()
            self.proc = None


def movie_set(world, rate=30):
    """The fixture's manifest (fps 30) over real (tiny) H.264 movies at `rate` fps, made
    once with ffmpeg: `run` decodes its movies before it opens the window."""
    d = os.path.join(world.root, "movie_set_%d" % rate)
    if os.path.isdir(d):
        return d
    m = fixtures.manifest()
    fixtures.stimulus_set(d, m)
    for e in m["expressions"]:
        for movie in e["movies"].values():
            subprocess.run(["ffmpeg", "-loglevel", "error", "-y", "-f", "lavfi", "-i",
                            "testsrc=size=64x80:rate=%d" % rate, "-frames:v", "6", "-c:v", "libx264",
                            "-pix_fmt", "yuv420p", os.path.join(d, movie)], check=True)
    return d


VSYNC_PROTOCOL = fixtures.GOOD_PROTOCOL.replace('policy = "paced-ok"', 'policy = "vsync"')


def run_cases():
    """`run` refused for lack of vsync (Xvfb) writes nothing into the study: not a schema
    into an empty study.sqlite, not the study rows of an existing one."""
    missing = [t for t in ("Xvfb", "ffmpeg") if not shutil.which(t)]
    skip = ("needs %s" % " and ".join(missing)) if missing else ""

    def case(name, study):
        x = XServer()

        def make(world, folder):
            x.start()
            p = text_file(folder, "vsync.toml", VSYNC_PROTOCOL)
            return ["run", "--protocol", p, "--stimuli", movie_set(world), "--study",
                    study(world, folder), "--participant", "R1"]
        return Case("run: vsync refused, " + name, make, r"display: no real vsync",
                    env=x.env, cleanup=x.stop, skip_reason=skip)

    def empty_db(world, folder):
        d = os.path.join(folder, "study")
        text_file(d, "study.sqlite", "")
        return d
    return [case("an empty study.sqlite", empty_db),
            case("an existing study", lambda w, f: study_copy(w, f)),
            case("a new study folder", lambda w, f: os.path.join(f, "new"))] + [
        Case("run: movies at 25 fps for movie_fps = 30", lambda w, f: [
            "run", "--protocol", w.protocol, "--stimuli", movie_set(w, 25), "--study",
            os.path.join(f, "new"), "--participant", "R1"],
            r"happy_A\.mp4: is 25 fps, and .*good\.toml has movie_fps = 30", skip_reason=skip)]


def half_everywhere(world, folder):
    """Every participant chooses A in exactly half the trials of every expression, in
    blocks of 1 of 3, 2 of 3 and 2 of 4 (trend scores equal up to rounding)."""
    rows = ["participant,expression,block,trial,a_side,response,chose_a,rt_s"]
    for p in range(5):
        k = 0
        for e in ["Happy", "Sad", "Surprise", "Fear", "Anger", "Disgust", "Agreement Yes"]:
            for b, pattern in enumerate([[1, 0, 0], [1, 1, 0], [1, 0, 1, 0]], 1):
                for chose in pattern:
                    k += 1
                    rows.append("P%d,%s,%d,%d,left,%s,%d,0.8" %
                                (p, e, b, k, "left" if chose else "right", chose))
    t = text_file(folder, "trials.csv", "\n".join(rows) + "\n")
    return ["analyze", "--trials", t, "--out", os.path.join(folder, "out")]


def degenerate_cases():
    return [Case("degenerate: analyze, every preference exactly 0.5", half_everywhere,
                 r"A vs B: 50 % \[45, 55\], BF10 = undefined, p \(Holm\) = undefined", valid=True)]


def cases():
    return (store_cases() + [trials_case(*t) for t in TRIALS] + output_cases() + disk_cases() +
            run_cases() + run_disk_cases() + degenerate_cases())
