"""Corpus cases: protocols, stimulus manifests and the numbers on the command line."""

import json
import os

import fixtures
from corpus_case import Case, text_file

P = fixtures.GOOD_PROTOCOL
ACR = '\n[design]\nkind = "acr"\n'  # a rating design of the set's conditions


def replace(old, new):
    def f(text):
        assert old in text, old
        return text.replace(old, new, 1)
    return f


def after(line, extra):
    return replace(line, line + "\n" + extra)


def simulate_with(protocol_text, world, folder, extra=()):
    p = text_file(folder, "p.toml", protocol_text)
    return ["simulate", "--protocol", p, "--stimuli", world.set, "--study",
            os.path.join(folder, "study"), "--participants", "2"] + list(extra)


PROTOCOL_CASES = [
    ("toml syntax", lambda t: t + "\n[[[\n", r"p\.toml:\d+: "),
    ("unknown table", lambda t: t + "\n[colour]\nx = 1\n", r"unknown key 'colour'"),
    ("unknown study key", after('seed = 3', 'colour = 1'), r"unknown key 'colour' in \[study\]"),
    ("name traversal", replace('name = "corpus"', 'name = "../../../tmp/x/evil"'),
     r"study name '\.\./\.\./\.\./tmp/x/evil'"),
    ("name with a space", replace('name = "corpus"', 'name = "my study"'), r"study name 'my study'"),
    ("name empty", replace('name = "corpus"', 'name = ""'), r"study name ''"),
    ("name too long", replace('name = "corpus"', 'name = "%s"' % ("a" * 65)), r"study name"),
    ("name newline", replace('name = "corpus"', 'name = "a\\nb"'), r"study name 'a\\x0ab'"),
    ("name NUL", replace('name = "corpus"', 'name = "a\\u0000b"'), r"p\.toml:\d+: "),
    ("name slash", replace('name = "corpus"', 'name = "a/b"'), r"study name 'a/b'"),
    ("name number", replace('name = "corpus"', 'name = 3'), r"'name' has the wrong type"),
    ("name missing", replace('name = "corpus"\n', ''), r"missing key 'name'"),
    ("blocks odd", replace('blocks = 2', 'blocks = 3'), r"counterbalanced"),
    ("blocks zero", replace('blocks = 2', 'blocks = 0'), r"blocks must be 1 to 1000"),
    ("blocks huge", replace('blocks = 2', 'blocks = 2000000000'), r"blocks must be 1 to 1000"),
    ("blocks overflow", replace('blocks = 2', 'blocks = 99999999999999999999'), r"p\.toml:\d+: "),
    ("blocks negative", replace('blocks = 2', 'blocks = -2'), r"blocks must be 1 to 1000"),
    ("blocks string", replace('blocks = 2', 'blocks = "two"'), r"'blocks' has the wrong type"),
    ("blocks float", replace('blocks = 2', 'blocks = 2.5'), r"'blocks' has the wrong type"),
    ("seed string", replace('seed = 3', 'seed = "x"'), r"'seed' has the wrong type"),
    ("no study table", replace('[study]', '[studdy]'), r"unknown key 'studdy'"),
    ("study not a table", lambda t: 'study = 5\n' + t.replace('[study]', '[x]'), r"p\.toml:\d+: "),
    ("no pairs table", replace('[pairs]', '[pears]'), r"unknown key 'pears'"),
    ("no pairs", replace('expressions = ["Happy", "Sad", "Surprise", "Agreement Yes"]', ''),
     r"no pairs"),
    ("expressions numbers", replace('["Happy", "Sad", "Surprise", "Agreement Yes"]', '[1, 2]'),
     r"expressions must be strings"),
    ("expression traversal",
     replace('["Happy", "Sad", "Surprise", "Agreement Yes"]', '["../x"]'),
     r"expression name '\.\./x'"),
    ("expression control", replace('["Happy", "Sad", "Surprise", "Agreement Yes"]', '["a\\tb"]'),
     r"expression name 'a\\x09b'"),
    ("expression unknown", replace('["Happy", "Sad", "Surprise", "Agreement Yes"]', '["Nope"]'),
     r"manifest\.json: has no expression 'Nope'"),
    ("expressions string", replace('["Happy", "Sad", "Surprise", "Agreement Yes"]', '"Happy"'),
     r"expressions must be an array"),
    ("key unknown", replace('left = "LEFT"', 'left = "NOTAKEY"'), r"is not a key name"),
    ("key lowercase", replace('left = "LEFT"', 'left = "left"'), r"is not a key name"),
    ("key empty", replace('left = "LEFT"', 'left = ""'), r"is not a key name"),
    ("keys identical", replace('left = "LEFT"', 'left = "RIGHT"'), r"both RIGHT"),
    ("key number", replace('left = "LEFT"', 'left = 5'), r"'left' has the wrong type"),
    ("keys unknown key", after('right = "RIGHT"', 'up = "UP"'), r"unknown key 'up' in \[keys\]"),
    ("refresh wraps", replace('refresh_hz = 60', 'refresh_hz = 3000000000'), r"out of range"),
    ("refresh zero", replace('refresh_hz = 60', 'refresh_hz = 0'),
     r"p\.toml:\d+: refresh_hz must be positive \(it is 0\)"),
    ("refresh 75", replace('refresh_hz = 60', 'refresh_hz = 75'), r"integer multiple"),
    ("refresh 2000", replace('refresh_hz = 60', 'refresh_hz = 2000'), r"at most 1000"),
    ("refresh float", replace('refresh_hz = 60', 'refresh_hz = 60.5'), r"wrong type"),
    ("fps zero", replace('movie_fps = 30', 'movie_fps = 0'),
     r"p\.toml:16: movie_fps must be positive \(it is 0\)"),
    ("fps negative", replace('movie_fps = 30', 'movie_fps = -30'),
     r"p\.toml:16: movie_fps must be positive \(it is -30\)"),
    ("background short", after('movie_fps = 30', 'background = [1, 2]'), r"background must be"),
    ("background range", after('movie_fps = 30', 'background = [0.5, 0.5, 2]'),
     r"background must be"),
    ("background string", after('movie_fps = 30', 'background = "grey"'), r"background must be"),
    ("width without distance", after('movie_fps = 30', 'pair_width_deg = 10.0'),
     r"go together"),
    ("width 200 degrees", after('movie_fps = 30', 'pair_width_deg = 200.0\nviewing_distance_cm = 60.0'),
     r"under 180"),
    ("distance negative", after('movie_fps = 30', 'viewing_distance_cm = -5.0'),
     r"must not be negative"),
    ("fullscreen string", after('movie_fps = 30', 'fullscreen = "yes"'), r"wrong type"),
    ("display unknown key", after('movie_fps = 30', 'gamma = 2.2'), r"unknown key 'gamma'"),
    ("policy unknown", replace('policy = "paced-ok"', 'policy = "fast"'), r"policy must be"),
    ("repeat number", after('policy = "paced-ok"', 'repeat_dropped_trials = 1'), r"wrong type"),
    ("instructions number", replace('start = "Which face moves more naturally?"', 'start = 5'),
     r"'start' has the wrong type"),
    ("questionnaire no id", replace('id = "age"\n', ''), r"missing key 'id'"),
    ("questionnaire type", replace('type = "number"', 'type = "slider"'), r"type must be"),
    ("questionnaire choice", replace('type = "number"', 'type = "choice"'), r"needs options"),
    ("questionnaire id slash", replace('id = "age"', 'id = "a/b"'), r"questionnaire id 'a/b'"),
    ("questionnaire number", lambda t: t.split("[[questionnaire]]")[0] + "questionnaire = 5\n",
     r"p\.toml:\d+: "),
    ("duplicate key", after('seed = 3', 'seed = 4'), r"p\.toml:\d+: "),
    ("expression twice", replace('"Sad", "Surprise"', '"Sad", "Happy"'),
     r"p\.toml:8: expression 'Happy' is listed twice"),
    ("questionnaire id twice", lambda t: t + '\n[[questionnaire]]\nid = "age"\ntype = "number"\n',
     r"p\.toml:\d+: questionnaire id 'age' is used twice"),
    ("questionnaire scale min >= max", replace('type = "number"', 'type = "scale"\nminimum = 5\nmaximum = 3'),
     r"p\.toml:29: the minimum of 'age' \(5\) must be below its maximum \(3\)"),
    ("questionnaire scale of 10 points", replace('type = "number"', 'type = "scale"\nminimum = 0\nmaximum = 9'),
     r"p\.toml:29: scale 'age' of 0 to 9 has 10 points; at most 9"),
    ("questionnaire unit on a scale", replace('type = "number"', 'type = "scale"\nunit = "years"'),
     r"p\.toml:28: 'unit' is for a number item, and 'age' is a scale item"),
    ("from_manifest with expressions", after('[pairs]', 'from_manifest = true'),
     r"p\.toml:9: expressions and from_manifest = true exclude each other"),
    ("monitor width zero", after('movie_fps = 30', 'monitor_width_mm = 0'),
     r"p\.toml:\d+: monitor_width_mm must be positive"),
    ("viewing distance NaN", after('movie_fps = 30', 'viewing_distance_cm = nan'),
     r"p\.toml:\d+: viewing_distance_cm must be finite"),
    ("seed negative", replace('seed = 3', 'seed = -3'), r"p\.toml:5: seed -3 is negative"),
    ("empty protocol", lambda t: "", r"missing \[study\]"),
    ("binary protocol", lambda t: "\x00\x01\x02garbage\xff", r"p\.toml:\d+: "),
    ("ratings: a scale of one point", lambda t: t + '\n[design]\nkind = "acr"\n\n[[design.question]]\n'
     'id = "q"\nprompt = "How good?"\nscale = "categories"\npoints = 1\nlabels = ["only"]\n',
     r"p\.toml:\d+: a scale of 1 point: a rating scale has 2 to 11"),
    ("ratings: labels that do not match the points", lambda t: t + '\n[design]\nkind = "acr"\n\n'
     '[[design.question]]\nid = "q"\nprompt = "How good?"\npoints = 5\nlabels = ["bad", "ok", "good"]\n',
     r"p\.toml:\d+: 3 labels for 5 points"),
    ("ratings: a slider whose range is empty", lambda t: t + '\n[design]\nkind = "acr"\n\n'
     '[[design.question]]\nid = "q"\nprompt = "How good?"\nscale = "slider"\nmin = 50\nmax = 50\n',
     r"p\.toml:\d+: a slider's range must run from min to a larger max"),
    ("ratings: a rating question on a pairs trial", lambda t: t + '\n[design]\nkind = "pairs"\n\n'
     '[[design.question]]\nid = "q"\nprompt = "Which?"\nscale = "acr"\n',
     r"p\.toml:\d+: scale: a rating scale goes with kind = \"acr\", \"dcr\" or \"mushra\""),
    ("ratings: dcr without a reference", lambda t: t + '\n[design]\nkind = "dcr"\n',
     r"p\.toml:\d+: kind = \"dcr\" needs reference"),
    ("ratings: an unknown scale", lambda t: t + '\n[design]\nkind = "acr"\n\n[[design.question]]\n'
     'id = "q"\nprompt = "How good?"\nscale = "stars"\n',
     r'p\.toml:\d+: scale = "stars": a scale is'),
    ("ratings: a MUSHRA design without a reference", lambda t: t + '\n[design]\nkind = "mushra"\n',
     r'p\.toml:\d+: kind = "mushra" needs reference = "NAME"'),
    ("ratings: sound with MUSHRA", lambda t: t + '\n[design]\nkind = "mushra"\nreference = "A"\n'
     '\n[audio]\nplay = "rated"\n', r'p\.toml:\d+: \[audio\] goes with pairs, XAB, acr and dcr designs'),
    ("ratings: a side's sound in a rating design", lambda t: t + '\n[design]\nkind = "acr"\n'
     '\n[audio]\nplay = "left"\n', r'p\.toml:\d+: play = "left": a rating design plays the rated clip'),
    ("ratings: an anchor of unknown kind", lambda t: t + '\n[design]\nkind = "mushra"\nreference = "A"\n'
     'anchors = ["lowpass"]\n', r'p\.toml:\d+: an anchor is "quarter_resolution" .*, not "lowpass"'),
    ("ratings: MUSHRA on categories", lambda t: t + '\n[design]\nkind = "mushra"\nreference = "A"\n\n'
     '[[design.question]]\nid = "q"\nprompt = "How good?"\nscale = "acr"\n',
     r'p\.toml:\d+: a MUSHRA trial rates each of its clips on a slider'),
    ("ratings: anchors on ACR", lambda t: t + '\n[design]\nkind = "acr"\nanchors = ["frame_drop"]\n',
     r'p\.toml:\d+: anchors go with kind = "mushra"'),
    ("ratings: a screening bound above 1", lambda t: t + "\n[exclusion]\nbt500_outside_above = 2\n",
     r"p\.toml:\d+: bt500_outside_above must lie between 0 and 1"),
    ("online: too many cells", lambda t: t + "\n[online]\ncells = 65\n",
     r"p\.toml:\d+: cells must be 0 \(none\) to 64, not 65"),
    ("online: a quota without cells", lambda t: t + "\n[online]\nquota_per_cell = 5\n",
     r"p\.toml:\d+: quota_per_cell needs cells"),
    ("online: a quota of 0", lambda t: t + "\n[online]\ncells = 2\nquota_per_cell = 0\n",
     r"p\.toml:\d+: quota_per_cell must be at least 1"),
    ("online: abandoned at once", lambda t: t + "\n[online]\nabandon_after_minutes = 0\n",
     r"p\.toml:\d+: abandon_after_minutes must be a number of minutes above 0"),
    ("online: unknown devices", lambda t: t + '\n[online]\ndevices = "tv"\n',
     r'p\.toml:\d+: devices = "tv": it must be "any", "desktop"'),
    ("online: a negative window", lambda t: t + "\n[online]\nmin_width_px = -1\n",
     r"p\.toml:\d+: min_width_px must be 0 \(any\) or more"),
    ("online: repeats past every trial", lambda t: t + "\n[online]\nmax_repeat_fraction = 1.5\n",
     r"p\.toml:\d+: max_repeat_fraction must be 0 to 1"),
    ("online: a screen-out code with a space", lambda t: t + '\n[online]\nscreen_out_code = "NO FIT"\n',
     r"p\.toml:\d+: .*screen-out code"),
]


def protocol_cases():
    out = []
    for name, change, needle in PROTOCOL_CASES:
        def make(world, folder, change=change):
            return simulate_with(change(P), world, folder)
        out.append(Case("protocol: " + name, make, needle))
    out.append(Case("approvals: a study without Prolific participants",
                    lambda w, f: ["approvals", "--study", w.study, "--out", os.path.join(f, "out")],
                    r"no participant of this study came by a Prolific link"))
    out.append(Case("links: Prolific refused by signed links",
                    lambda w, f: ["links", "--prolific", "--protocol", text_file(
                        f, "p.toml", P + "\n[online]\nrequire_signed_links = true\n")],
                    r"p\.toml.*require_signed_links is set without prolific_study_id"))
    out.append(Case("protocol: missing file",
                    lambda w, f: ["simulate", "--protocol", os.path.join(f, "nope.toml"),
                                  "--study", os.path.join(f, "s")], r"nope\.toml"))
    out.append(Case("protocol: a folder",
                    lambda w, f: ["simulate", "--protocol", f, "--study", os.path.join(f, "s")],
                    r"facestudy: .+"))
    return out


def with_manifest(change):
    def make(world, folder):
        m = fixtures.manifest()
        text = change(m)
        setdir = os.path.join(folder, "set")
        if isinstance(text, dict):
            fixtures.stimulus_set(setdir, text)
        else:
            fixtures.stimulus_set(setdir)
            text_file(setdir, "manifest.json", text)
        return simulate_with(P, world, folder)[:3] + [
            "--stimuli", setdir, "--study", os.path.join(folder, "study"), "--participants", "2"]
    return make


def set_expr(key, value, index=0):
    def f(m):
        m["expressions"][index][key] = value
        return m
    return f


MANIFEST_CASES = [
    ("not JSON", lambda m: "{ nope", r"manifest\.json: is not valid JSON"),
    ("empty file", lambda m: "", r"manifest\.json: is not valid JSON"),
    ("an array", lambda m: "[]", r"manifest\.json: .*has no \"expressions\""),
    ("expressions object", lambda m: json.dumps({"expressions": {}}), r"expressions"),
    ("head speed string", set_expr("head_speed_mm_s", "fast"), r"head_speed_mm_s"),
    ("duration object", set_expr("duration_s", {}), r"duration_s"),
    ("name number", set_expr("name", 5), r"name"),
    ("name empty", set_expr("name", ""), r"name"),
    ("name newline", set_expr("name", "Ha\nppy"), r"expression name 'Ha\\x0appy'"),
    ("name slash", set_expr("name", "a/b"), r"expression name 'a/b'"),
    ("movies missing", lambda m: (m["expressions"][0].pop("movies"), m)[1], r"movies"),
    ("movie traversal", set_expr("movies", {"A": "../../x_A.mp4", "B": "happy_B.mp4"}),
     r"leads out of"),
    ("movie absolute", set_expr("movies", {"A": "/etc/passwd", "B": "happy_B.mp4"}),
     r"is absolute"),
    ("movie empty", set_expr("movies", {"A": "", "B": "happy_B.mp4"}), r"empty movie"),
    ("weights traversal", set_expr("weights", {"A": "../../../etc/shadow", "B": "w.csv"}),
     r"leads out of"),
    ("frames huge", set_expr("frames", 10 ** 12), r"frames"),
    ("frames string", set_expr("frames", "many"), r"frames"),
    ("fps string", lambda m: (m.__setitem__("fps", "30"), m)[1], r"fps"),
    ("head speed negative", set_expr("head_speed_mm_s", -20.0),
     r"manifest\.json: expressions\[0\]\.head_speed_mm_s: is negative"),
    ("fps not the protocol's", lambda m: (m.__setitem__("fps", 25), m)[1],
     r"manifest\.json: fps: its movies are 25 fps, and .*p\.toml has movie_fps = 30"),
    ("duplicate name", lambda m: (m["expressions"].append(dict(m["expressions"][0])), m)[1],
     r"Happy"),
]


def manifest_cases():
    out = [Case("manifest: " + n, with_manifest(c), needle) for n, c, needle in MANIFEST_CASES]

    def missing_movie(world, folder):
        args = with_manifest(lambda m: m)(world, folder)
        os.remove(os.path.join(folder, "set", "sad_B.mp4"))
        return args
    out.append(Case("manifest: movie file missing", missing_movie, r"sad_B\.mp4: movie of 'Sad'"))

    def no_manifest(world, folder):
        os.makedirs(os.path.join(folder, "set"))
        return simulate_with(P, world, folder)[:3] + [
            "--stimuli", os.path.join(folder, "set"), "--study", os.path.join(folder, "s")]
    out.append(Case("manifest: none", no_manifest, r"manifest\.json: cannot be opened"))
    return out


def cli(args_fn, needle, name):
    return Case("flags: " + name, args_fn, needle)


def flag_cases():
    def sim(*extra):
        return lambda w, f: ["simulate", "--protocol", w.protocol, "--stimuli", w.set, "--study",
                             os.path.join(f, "s")] + list(extra)

    def power(*extra):
        return lambda w, f: ["power", "--protocol", w.protocol, "--stimuli", w.set, "--out",
                             os.path.join(f, "power")] + list(extra)

    def run(pid):
        return lambda w, f: ["run", "--protocol", w.protocol, "--stimuli", w.set, "--study",
                             os.path.join(f, "s"), "--participant", pid]
    out = [
        cli(sim("--participants", "-1"), r"--participants", "simulate participants -1"),
        cli(sim("--participants", "0"), r"--participants", "simulate participants 0"),
        cli(sim("--participants", "2000000000"), r"--participants", "simulate participants 2e9"),
        cli(sim("--participants", "abc"), r"--participants: 'abc' is not a whole number",
            "simulate participants abc"),
        cli(sim("--participants", "2.5"), r"--participants: '2\.5' is not a whole number",
            "simulate participants 2.5"),
        cli(sim("--seed", "-5"), r"--seed: '-5' is not a seed: a whole number from 0 to 2\^64-1 ",
            "simulate seed negative"),
        cli(sim("--seed", "18446744073709551616"), r"--seed: .* 0 to 2\^64-1",
            "simulate seed 2^64"),
        cli(power("--participants", "10:40:5", "--simulations", "abc"),
            r"--simulations: 'abc' is not a whole number", "power simulations abc"),
        cli(lambda w, f: ["demo", "--participants", "abc", "--out", os.path.join(f, "d")],
            r"--participants: 'abc' is not a whole number", "demo participants abc"),
        cli(sim("--lapse", "2"), r"--lapse", "simulate lapse 2"),
        cli(sim("--lapse", "nan"), r"--lapse", "simulate lapse nan"),
        cli(sim("--lapse", "-0.1"), r"--lapse", "simulate lapse negative"),
        cli(sim("--speed-slope", "inf"), r"--speed-slope", "simulate slope inf"),
        cli(sim("--bogus"), r"bogus", "simulate unknown flag"),
        cli(sim("--quality", "A=0.5"), r"--quality: qualities are for rating designs",
            "simulate quality on a design of choices"),
        cli(power("--participants", "4", "--quality", "A=0.5"),
            r"--quality: qualities are for rating designs", "power quality on a design of choices"),
        cli(lambda w, f: simulate_with(P + ACR, w, f, ["--quality", "Z=0.5"]),
            r"--quality: 'Z' is no condition the design rates", "simulate quality unknown condition"),
        cli(lambda w, f: simulate_with(P + ACR, w, f, ["--quality", "A=1.5"]),
            r"--quality: 'A=1\.5': a quality is a fraction of the scale, 0 to 1",
            "simulate quality out of range"),
        cli(lambda w, f: simulate_with(P + ACR, w, f, ["--worth", "A=0.5"]),
            r"--worth: worths are for choices", "simulate worth on a rating design"),
        cli(lambda w, f: simulate_with(P + ACR, w, f, ["--observer", text_file(
            f, "obs.toml", "[rater]\nbias = 0.1\n")]),
            r"obs\.toml:2: unknown key 'bias' in \[rater\]", "simulate rater file unknown key"),
        cli(lambda w, f: ["run", "--protocol", text_file(f, "p.toml", P + '\n[design]\nkind = "dcr"\n'
                                                      'reference = "A"\n'), "--stimuli", w.set,
                          "--study", os.path.join(f, "s"), "--participant", "P1"],
            r'p\.toml:\d+: kind = "dcr": the lab window \(facestudy run\) rates acr trials',
            "run a dcr design in the window"),
        cli(lambda w, f: ["run", "--protocol", text_file(f, "p.toml", P + ACR + "".join(
            f'\n[[design.question]]\nid = "q{i}"\nprompt = "Q{i}?"\n' for i in range(4))),
                          "--stimuli", w.set, "--study", os.path.join(f, "s"), "--participant", "P1"],
            r"p\.toml:\d+: the lab window shows at most 3 rating questions on one screen; this "
            r"design asks 4", "run four rating questions in the window"),
        cli(lambda w, f: simulate_with(P + ACR, w, f, ["--visual"]),
            r"p\.toml:\d+: kind = \"acr\": facestudy simulate --visual drives the window with choices",
            "simulate a rating design in the window"),
        cli(power("--participants", "10:2000000000:1"), r"--participants", "power range huge"),
        cli(power("--participants", "10:40:0"), r"--participants", "power step 0"),
        cli(power("--participants", "40:10:5"), r"--participants", "power range descending"),
        cli(power("--participants", "a:b:c"), r"--participants", "power range letters"),
        cli(power("--participants", "1"), r"--participants", "power one participant"),
        cli(power("--participants", "10:40:5", "--simulations", "0"), r"--simulations",
            "power simulations 0"),
        cli(power("--participants", "10:40:5", "--simulations", "2000000000"), r"--simulations",
            "power simulations 2e9"),
        cli(power("--participants", "50000:100000:10000", "--simulations", "900000"),
            r"--simulations: asks for", "power work over the limit"),
        cli(lambda w, f: ["demo", "--participants", "-1", "--out", os.path.join(f, "d")],
            r"--participants", "demo participants -1"),
        cli(lambda w, f: ["demo", "--participants", "100000", "--out", os.path.join(f, "d")],
            r"--participants", "demo participants 1e5"),
        cli(lambda w, f: ["analyze", "--trials", w.trials, "--alpha", "2", "--out",
                          os.path.join(f, "a")], r"--alpha", "analyze alpha 2"),
        cli(lambda w, f: ["analyze", "--trials", w.trials, "--alpha", "nan", "--out",
                          os.path.join(f, "a")], r"--alpha", "analyze alpha nan"),
        cli(lambda w, f: ["analyze", "--out", os.path.join(f, "a")], r"analyze", "analyze nothing"),
        cli(lambda w, f: ["analyze", "--trials", w.trials, "--study", w.study, "--out",
                          os.path.join(f, "a")], r"--trials excludes --study",
            "analyze trials with study"),
        cli(run("../../../../tmp/x/PID"), r"participant id '\.\./\.\./\.\./\.\./tmp/x/PID'",
            "run participant traversal"),
        cli(run(""), r"participant id ''", "run participant empty"),
        cli(run("P 1"), r"participant id 'P 1'", "run participant space"),
        cli(run("P\x01"), r"participant id 'P\\x01'", "run participant control"),
        cli(run("x" * 65), r"participant id", "run participant long"),
        cli(lambda w, f: ["stimuli", "--actors", w.actors, "--render-threads", "99", "--out",
                          os.path.join(f, "st")], r"render-threads", "stimuli threads 99"),
        cli(lambda w, f: ["stimuli", "--actors", w.actors, "--subdivision", "5", "--out",
                          os.path.join(f, "st")], r"subdivision", "stimuli subdivision 5"),
        cli(lambda w, f: ["stimuli", "--out", os.path.join(f, "st")], r"stimuli",
            "stimuli no inputs"),
        cli(lambda w, f: ["stimuli", "--actors", w.actors, "--basis",
                          os.path.join(w.actors, "mocap", "basis"), "--out",
                          os.path.join(f, "st")], r"--actors excludes --basis",
            "stimuli actors with basis"),
        cli(lambda w, f: ["stimuli", "--model", os.path.join(w.actors, "scan"), "--actors",
                          w.actors, "--out", os.path.join(f, "st")], r"--actors excludes --model",
            "stimuli actors with model"),
        cli(lambda w, f: ["solve", "--out", os.path.join(f, "w.csv")], r"solve", "solve no inputs"),
    ] + [
        cli(lambda w, f, v=v: ["solve", "--basis", os.path.join(w.actors, "mocap", "basis"),
                               "--take", w.take_c3d, "--out", os.path.join(f, "w.csv"),
                               "--max-gap", v, "--quiet"],
            r"--max-gap: max_gap_s must be 0 to 3600 seconds", "solve max-gap " + v)
        for v in ("-1", "inf", "1e10", "nan")
    ] + [
        cli(lambda w, f: ["frobnicate"], r"frobnicate", "unknown command"),
        cli(lambda w, f: ["actors", "--out", os.path.join(f, "a"), "--seed", "-5"],
            r"--seed: '-5' is not a seed: a whole number from 0 to 2\^64-1", "actors negative seed"),
    ]
    return out


def cases():
    return protocol_cases() + manifest_cases() + flag_cases()
