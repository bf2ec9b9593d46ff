#!/usr/bin/env bash
# End-to-end tests of the facestudy command line, as a user runs it.
#   cli_test.sh FACESTUDY TOOLS_DIR SHARED_DIR
set -u
fs=$1 tools=$2 shared=$3
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
pass=0 fail=0
ok() { pass=$((pass + 1)); echo "ok: $1"; }
bad() { fail=$((fail + 1)); echo "FAIL: $1"; }

# expect_bad_input NAME OUTPUT_PATH NEEDLE -- command...: exit 2, one stderr line that
# starts with "facestudy: " and contains NEEDLE, and OUTPUT_PATH not created.
expect_bad_input() {
  local name=$1 out=$2 needle=$3
  shift 4
  "$@" >"$tmp/stdout" 2>"$tmp/stderr"
  local rc=$? lines
  lines=$(wc -l <"$tmp/stderr")
  if [ $rc -ne 2 ]; then bad "$name: exit $rc, expected 2 ($(head -c 300 "$tmp/stderr"))"; return; fi
  if [ "$lines" -ne 1 ]; then bad "$name: $lines stderr lines, expected 1"; cat "$tmp/stderr"; return; fi
  if ! grep -q "^facestudy: .*$needle" "$tmp/stderr"; then bad "$name: stderr '$(cat "$tmp/stderr")' lacks '$needle'"; return; fi
  if [ -n "$out" ] && ls "$out"* >/dev/null 2>&1; then bad "$name: left output behind: $(ls -d "$out"*)"; return; fi
  ok "$name -> $(cat "$tmp/stderr")"
}

# --- help and exit codes
"$fs" --help >/dev/null && ok "--help" || bad "--help"
for c in actors convert inspect solve stimuli import plan simulate export analyze power observer demo; do "$fs" $c --help >/dev/null && ok "$c --help" || bad "$c --help"; done
"$fs" frobnicate >/dev/null 2>&1; [ $? -eq 2 ] && ok "unknown command exits 2" || bad "unknown command"

# --- signed participant links (serve's require_signed_links)
protocols=$(cd "$tools/../../protocols" && pwd)
if "$fs" links --protocol "$protocols/quick.toml" --study "$tmp/links" --count 5 \
    --base-url "https://lab.example/study" >"$tmp/links.txt" 2>"$tmp/links.err"; then
  csv="$tmp/links/links.csv"
  [ "$(wc -l <"$csv")" -eq 6 ] && [ "$(cut -d, -f1 "$csv" | sort -u | wc -l)" -eq 6 ] &&
    [ "$(grep -c '^p[0-9a-f]\{12\},https://lab.example/study?participant=p[0-9a-f]\{12\}&sig=[0-9a-f]\{24\}$' "$csv")" -eq 5 ] &&
    [ "$(stat -c %a "$tmp/links/web_secret")" = 600 ] && grep -q "require_signed_links is not set" "$tmp/links.err" &&
    ok "links: 5 distinct signed links, the secret 0600, a warning for a protocol that does not require them" ||
    bad "links output: $(head -3 "$csv") $(cat "$tmp/links.err")"
else
  bad "links: $(cat "$tmp/links.err")"
fi
expect_bad_input "links: a base URL that is not http(s)" "$tmp/links2" "must start with https://" -- \
  "$fs" links --protocol "$protocols/quick.toml" --study "$tmp/links2" --count 2 --base-url ftp://x

# --- the built-in data set, read by the independent reader
if "$fs" actors --out "$tmp/actors" --quiet >"$tmp/actors.txt"; then
  ok "actors: $(head -2 "$tmp/actors.txt" | tr '\n' ' ')"
  n=0 wrong=0
  for f in "$tmp"/actors/mocap/basis/*.c3d "$tmp"/actors/mocap/takes/*.c3d; do
    n=$((n + 1))
    python3 "$tools/c3d_reference.py" "$f" | python3 -c 'import json,sys; d=json.load(sys.stdin); sys.exit(0 if d["markers"]==72 and d["rate_hz"]==120.0 else 1)' || wrong=$((wrong + 1))
  done
  [ $n -eq 32 ] && [ $wrong -eq 0 ] && ok "independent reader: $n recordings, 72 points at 120 Hz" || bad "independent reader: $wrong of $n wrong"
  "$fs" inspect "$tmp/actors/scan" --json | python3 -c 'import json,sys; d=json.load(sys.stdin); sys.exit(0 if d["shapes"] and d["vertices"]>3900 and len(d["look_shapes"])==8 and d["look_shapes"][0]["label"]=="eyeLookDown_L" else 1)' && ok "inspect OBJ folder --json: AU shapes and the 8 look shapes" || bad "inspect OBJ folder"
  # A round trip through every format keeps the samples.
  take="$tmp/actors/mocap/takes/happy.c3d"
  "$fs" convert "$take" "$tmp/happy.trc" >/dev/null && "$fs" convert "$tmp/happy.trc" "$tmp/happy2.c3d" >/dev/null &&
    "$fs" convert "$tmp/happy2.c3d" "$tmp/happy2.csv" >/dev/null && "$fs" convert "$take" "$tmp/happy.csv" >/dev/null &&
    "$fs" convert "$tmp/happy.csv" "$tmp/happy3.csv" >/dev/null &&
    python3 "$tools/compare_marker_csv.py" "$tmp/happy.csv" "$tmp/happy2.csv" 1e-4 >/dev/null &&
    python3 "$tools/compare_marker_csv.py" "$tmp/happy.csv" "$tmp/happy3.csv" 0 >/dev/null &&
    ok "C3D -> TRC -> C3D -> CSV round trip" || bad "round trip"
  # The scan face as glTF and back: the same AU shapes and look shapes, the same triangles.
  "$fs" convert "$tmp/actors/scan" "$tmp/face.glb" >/dev/null && "$fs" convert "$tmp/face.glb" "$tmp/face_obj" >/dev/null &&
    "$fs" inspect "$tmp/face.glb" --json | python3 -c 'import json,sys; d=json.load(sys.stdin); sys.exit(0 if d["format"]=="gltf" and len(d["shapes"])==57 and len(d["look_shapes"])==8 and d["triangles"]==50996 and not d["warnings"] else 1)' &&
    [ "$(ls "$tmp/face_obj"/AU*.obj | wc -l)" = 57 ] && [ "$(ls "$tmp/face_obj"/eyeLook*.obj | wc -l)" = 8 ] &&
    ok "OBJ folder -> .glb -> OBJ folder: 57 AU shapes, 8 look shapes" || bad "glTF round trip"
  printf '{"asset":{"version":"2.0"},"meshes":[{"primitives":[{"attributes":{"POSITION":0}}]}]}' >"$tmp/flat.gltf"
  expect_bad_input "glTF without morph targets" "$tmp/flat_obj" "flat.gltf: meshes: no mesh has morph targets" -- "$fs" convert "$tmp/flat.gltf" "$tmp/flat_obj"
else
  bad "actors"
fi

# --- real files of three vendors against the independent reader
if [ -d "$shared/data/c3d" ]; then
  for v in Vicon Qualisys Optotrak; do
    "$fs" convert "$shared/data/c3d/$v.c3d" "$tmp/$v.csv" >/dev/null 2>"$tmp/$v.warn" &&
      python3 "$tools/c3d_reference.py" "$shared/data/c3d/$v.c3d" --csv "$tmp/$v.ref.csv" >/dev/null &&
      msg=$(python3 "$tools/compare_marker_csv.py" "$tmp/$v.csv" "$tmp/$v.ref.csv" 1e-4) &&
      ok "convert $v.c3d matches the independent reader: $msg" || bad "convert $v.c3d"
  done
  grep -q "declares 1149 frames but holds 29" "$tmp/Optotrak.warn" && ok "Optotrak warning" || bad "Optotrak warning missing"
else
  echo "skip: $shared/data/c3d not found; vendor C3D files not tested"
fi

# --- bad input: one line, exit 2, nothing written
printf 'PathFileType\t4\t(X/Y/Z)\tx.trc\nDataRate\tCameraRate\tNumFrames\tNumMarkers\tUnits\nX\t120\t2\t1\tmm\nFrame#\tTime\tA\t\t\n\t\tX1\tY1\tZ1\n\n1\t0\t1\t2\t3\n2\t0.00833\tNaN\t2\t3\n' >"$tmp/nan.trc"
sed -i 's/^X\t120/120\t120/' "$tmp/nan.trc"
printf 'PathFileType\t4\t(X/Y/Z)\tx.trc\nDataRate\tCameraRate\tNumFrames\tNumMarkers\tUnits\n120\t120\t2\t1\tmm\nFrame#\tTime\tA\t\t\n\t\tX1\tY1\tZ1\n\n1\t0\t1\t2\t3\n2\t0.00833\t1\t2\n' >"$tmp/short.trc"
if [ -f "$tmp/actors/mocap/takes/happy.c3d" ]; then
  head -c 300 "$tmp/actors/mocap/takes/happy.c3d" >"$tmp/truncated.c3d"
  python3 - "$tmp/actors/mocap/takes/happy.c3d" "$tmp" <<'PY'
import sys
b = bytearray(open(sys.argv[1], "rb").read())
magic = bytearray(b); magic[1] = 0x42
open(sys.argv[2] + "/magic.c3d", "wb").write(magic)
at = b.find(b"LABELS") + 6 + 2 + 1 + 1 + 1  # second dimension of POINT:LABELS
assert b[at] == 72
b[at] = 70
open(sys.argv[2] + "/labels.c3d", "wb").write(b)
PY
  expect_bad_input "truncated C3D" "$tmp/out1.csv" "truncated.c3d: .*truncated" -- "$fs" convert "$tmp/truncated.c3d" "$tmp/out1.csv"
  expect_bad_input "wrong magic byte" "$tmp/out2.csv" "magic.c3d: .*not a C3D file" -- "$fs" convert "$tmp/magic.c3d" "$tmp/out2.csv"
  expect_bad_input "label count" "$tmp/out3.csv" "labels.c3d: .*70 labels for 72 points" -- "$fs" convert "$tmp/labels.c3d" "$tmp/out3.csv"
  mkdir -p "$tmp/topo" && cp "$tmp/actors/scan/neutral.obj" "$tmp/actors/scan/AU01.obj" "$tmp/topo/" &&
    head -n -5 "$tmp/actors/scan/AU12.obj" >"$tmp/topo/AU12.obj"
  expect_bad_input "OBJ topology" "" "AU12.obj: .*triangles, but neutral.obj has" -- "$fs" inspect "$tmp/topo"
fi
expect_bad_input "TRC NaN" "$tmp/out4.csv" "nan.trc:8: .*NaN" -- "$fs" convert "$tmp/nan.trc" "$tmp/out4.csv"
expect_bad_input "TRC short row" "$tmp/out5.csv" "short.trc:8: row has 4 fields, expected 5" -- "$fs" convert "$tmp/short.trc" "$tmp/out5.csv"
expect_bad_input "missing file" "$tmp/out6.csv" "nope.c3d: cannot be opened" -- "$fs" convert "$tmp/nope.c3d" "$tmp/out6.csv"
# The input is read and judged before the output's name: a broken take gets its own error
# whatever OUT is called (a broken marker CSV to x.c3d is not told to name it .csv), and only
# a good one is told that OUT names no format.
expect_bad_input "broken input to a bad output name: the input's error" "$tmp/out7.xyz" "nan.trc:8: .*NaN" -- \
  "$fs" convert "$tmp/nan.trc" "$tmp/out7.xyz"
printf 'frame,time_s,A_x,A_y,A_z\n0,0,1,2,3\n1,0.01,1,2,3\n' >"$tmp/good_markers.csv"
expect_bad_input "unknown extension" "$tmp/out7.xyz" "out7.xyz: unknown marker file extension" -- "$fs" convert "$tmp/good_markers.csv" "$tmp/out7.xyz"
printf '' >"$tmp/bm_empty.csv"
printf 'hello world\nfoo bar\n' >"$tmp/bm_garbage.csv"
printf 'frame,time_s,A_x,A_y,A_z\n' >"$tmp/bm_noframes.csv"
printf 'time_s,frame,A_x,A_y,A_z\n0,0,1,2,3\n0.01,1,1,2,3\n' >"$tmp/bm_swapped.csv"
printf 'frame;time_s;A_x;A_y;A_z\n0;0;1;2;3\n1;0.01;1;2;3\n' >"$tmp/bm_semicolons.csv"
printf '\xef\xbb\xbfframe,time_s,A_x,A_y,A_z\n0,0,1,2,3\n1,0.01,1,2,3\n' >"$tmp/bm_bom.csv"
for b in empty garbage noframes swapped semicolons bom; do
  expect_bad_input "broken marker CSV ($b) to .c3d: the input's error" "$tmp/bm_$b.c3d" "bm_$b.csv:[0-9]*: " -- \
    "$fs" convert "$tmp/bm_$b.csv" "$tmp/bm_$b.c3d"
done

# --- blendshape captures (cli_captures.sh, sourced: it shares this script's helpers)
. "$(dirname "$0")/cli_captures.sh"
expect_bad_input "unwritable output" "" "cannot be" -- "$fs" actors --out /proc/facestudy-actors --quiet
expect_bad_input "bad flag" "" "seed" -- "$fs" actors --seed banana

# --- motion analysis
if [ -d "$tmp/actors" ]; then
  A="$tmp/actors"
  if "$fs" solve --basis "$A/mocap/basis" --take "$A/mocap/takes/happy.c3d" --model "$A/scan" --out "$tmp/happy_a.csv" \
      --plot "$tmp/happy.png" >/dev/null && [ -s "$tmp/happy.png" ] && [ -s "$tmp/happy_a_head_pose.csv" ] &&
      head -1 "$tmp/happy_a.csv" | grep -q '^frame,time_s,AU01,AU02,AU04,AU05,AU06,AU07,AU09,AU10,AU12,AU14,AU15,AU17,AU20,AU23,AU25,AU26,AU45,residual_mm$' &&
      [ "$(wc -l <"$tmp/happy_a.csv")" -eq 529 ]; then ok "solve technique A: weights, head pose, plot"; else bad "solve technique A"; fi
  "$fs" solve --basis "$A/mocap/basis" --take "$A/mocap/takes/happy.c3d" --model "$A/scan" --technique B --out "$tmp/happy_b.csv" >/dev/null &&
    head -1 "$tmp/happy_b.csv" | grep -q '^frame,time_s,peak,AU45,residual_mm$' && ok "solve technique B" || bad "solve technique B"
  "$fs" solve --actors "$A" --evaluate --json | python3 -c '
import json, sys
d = json.load(sys.stdin)
assert len(d["expressions"]) == 24, len(d["expressions"])
assert all(set(e) >= {"name", "technique", "au_correlation_median", "au_rmse_median", "residual_mm_rms"} for e in d["expressions"])
assert d["median_correlation_a"] >= 0.95 and d["median_rmse_a"] <= 0.05, d
print("r %.3f RMSE %.3f residual %.3f mm" % (d["median_correlation_a"], d["median_rmse_a"], d["median_residual_mm_a"]))' >"$tmp/eval.txt" &&
    ok "solve --evaluate --json: $(cat "$tmp/eval.txt")" || bad "solve --evaluate"
  "$fs" convert "$A/mocap/takes/sad.c3d" "$tmp/sad.csv" >/dev/null
  python3 - "$tmp" <<'PY'
import sys
t = sys.argv[1]
rows = open(t + "/sad.csv").read().splitlines()
head = rows[0].split(",")
lmc = [i for i, h in enumerate(head) if h.startswith("LMC_")]
# Missing marker (LMC dropped) and an extra one (NOSEB renamed).
out = []
for r in rows:
    f = r.split(",")
    f = [x for i, x in enumerate(f) if i not in lmc]
    out.append(",".join(f).replace("NOSEB_", "BINDI_") if r is rows[0] else ",".join(f))
open(t + "/sad_markers.csv", "w").write("\n".join(out) + "\n")
# A marker missing in every frame.
out = [rows[0]]
for r in rows[1:]:
    f = r.split(",")
    for i in lmc: f[i] = ""
    out.append(",".join(f))
open(t + "/sad_allmissing.csv", "w").write("\n".join(out) + "\n")
PY
  mkdir -p "$tmp/dupbasis" "$tmp/nobasis" && cp "$A/mocap/basis/AU01.c3d" "$A/mocap/basis/AU12.c3d" "$tmp/dupbasis/" &&
    cp "$A/mocap/basis/AU01.c3d" "$tmp/dupbasis/AU02.c3d" && touch "$tmp/nobasis/readme.txt"
  expect_bad_input "take with other markers" "$tmp/w1.csv" "sad_markers.csv: markers do not match the basis: missing LMC, NOSEB; extra BINDI" -- \
    "$fs" solve --basis "$A/mocap/basis" --take "$tmp/sad_markers.csv" --out "$tmp/w1.csv"
  expect_bad_input "all-missing marker" "$tmp/w2.csv" "sad_allmissing.csv: marker LMC is missing in every frame" -- \
    "$fs" solve --basis "$A/mocap/basis" --take "$tmp/sad_allmissing.csv" --out "$tmp/w2.csv"
  expect_bad_input "absent alignment markers" "$tmp/w3.csv" "alignment markers absent: FOO, BAR" -- \
    "$fs" solve --basis "$A/mocap/basis" --take "$tmp/sad.csv" --align-markers FOO,NOSEB,BAR --out "$tmp/w3.csv"
  expect_bad_input "collinear alignment markers" "$tmp/w4.csv" "alignment markers are collinear; choose others with --align-markers" -- \
    "$fs" solve --basis "$A/mocap/basis" --take "$tmp/sad.csv" --align-markers NOSEB,NOSET,NOSEB --out "$tmp/w4.csv"
  expect_bad_input "duplicate AUs in the basis" "$tmp/w5.csv" "AU01 and AU02 have the same marker displacements (cosine > 0.999): leave one out with --aus" -- \
    "$fs" solve --basis "$tmp/dupbasis" --take "$tmp/sad.csv" --out "$tmp/w5.csv"
  expect_bad_input "basis without AU files" "$tmp/w6.csv" "nobasis: no AU recordings" -- \
    "$fs" solve --basis "$tmp/nobasis" --take "$tmp/sad.csv" --out "$tmp/w6.csv"
  cp "$A/mocap/basis/AU01.c3d" "$A/mocap/basis/AU09.c3d" "$A/mocap/basis/AU38.c3d" "$tmp/nobasis/"
  "$fs" solve --basis "$tmp/nobasis" --take "$tmp/sad.csv" --out "$tmp/w7.csv" >/dev/null 2>"$tmp/w7.err"
  grep -q "AU09 and AU38 are nearly collinear" "$tmp/w7.err" && ok "nearly collinear AUs warned: $(head -1 "$tmp/w7.err")" || bad "collinear warning: $(cat "$tmp/w7.err")"
fi

# --- stimulus synthesis on two takes of the built-in actors (the full set: bench/stimuli_bench.sh)
if [ -d "$tmp/actors" ]; then
  A="$tmp/actors"
  mkdir -p "$tmp/two"
  cp "$A/mocap/takes/happy.c3d" "$A/mocap/takes/agreement_yes.c3d" "$tmp/two/"
  if "$fs" stimuli --basis "$A/mocap/basis" --takes "$tmp/two" --model "$A/scan" --out "$tmp/set" --quiet >"$tmp/set.txt" 2>&1; then
    python3 - "$tmp/set" <<'PY' && ok "stimuli: manifest, movies checked by ffprobe, pictures" || bad "stimuli outputs"
import json, os, subprocess, sys
d = sys.argv[1]
m = json.load(open(os.path.join(d, "manifest.json")))
assert len(m["expressions"]) == 2
for e in m["expressions"]:
    for k in ("name", "duration_s", "head_speed_mm_s", "mesh_difference_mm", "movies"):
        assert k in e, k
    assert not e["face_touches_frame_border"], e["name"]
    assert 0.3 < e["face_coverage_start"]["A"] < 0.6, e["face_coverage_start"]
    for t in ("A", "B"):
        out = subprocess.run(["ffprobe", "-v", "error", "-count_frames", "-select_streams", "v:0", "-show_entries",
                              "stream=codec_name,width,height,pix_fmt,nb_read_frames,avg_frame_rate", "-of", "json",
                              os.path.join(d, e["movies"][t])], capture_output=True, text=True, check=True).stdout
        s = json.loads(out)["streams"][0]
        assert (s["codec_name"], s["width"], s["height"], s["pix_fmt"], s["avg_frame_rate"]) == ("h264", 480, 640, "yuv420p", "30/1"), s
        assert int(s["nb_read_frames"]) == round(e["duration_s"] * 30), (s, e["duration_s"])
        head = open(os.path.join(d, e["movies"][t]), "rb").read(4096)
        assert head.find(b"moov") >= 0, "not faststart"
for f in ("contact_sheet.png", "happy_A_filmstrip.png", "agreement_yes_B_filmstrip.png"):
    assert os.path.getsize(os.path.join(d, "pictures", f)) > 10000, f
# glTF: the binary container, the JSON chunk, morph targets matching the weights animation.
import struct
for e in m["expressions"]:
    for t in ("A", "B"):
        b = open(os.path.join(d, e["gltf"][t]), "rb").read()
        magic, version, length = struct.unpack_from("<III", b, 0)
        assert magic == 0x46546C67 and version == 2 and length == len(b)
        jl, jt = struct.unpack_from("<II", b, 12)
        g = json.loads(b[20:20 + jl])
        bl, bt = struct.unpack_from("<II", b, 20 + jl)
        assert jt == 0x4E4F534A and bt == 0x004E4942 and g["buffers"][0]["byteLength"] == bl
        for v in g["bufferViews"]:
            assert v["byteOffset"] + v["byteLength"] <= bl
        prim = g["meshes"][0]["primitives"][0]
        targets = len(prim["targets"])
        assert targets == (17 if t == "A" else 2), targets
        anim = g["animations"][0]
        w = anim["samplers"][anim["channels"][0]["sampler"]]
        assert g["accessors"][w["output"]]["count"] == targets * g["accessors"][w["input"]]["count"]
PY
  else
    bad "stimuli: $(tail -3 "$tmp/set.txt")"
  fi
  # Khronos's validator, as scripts/setup-debian.sh installs it (nothing downloaded here).
  gv=${FACESTUDY_TOOLS:-/usr/local/lib/facestudy-tools}/gltf-validator-2.0.0-dev.3.10/node_modules
  if [ -d "$tmp/set/gltf" ] && [ -f "$gv/gltf-validator/package.json" ]; then
    NODE_PATH="$gv" node "$tools/gltf_validate.js" "$tmp"/set/gltf/*.glb $(ls "$tmp/face.glb" 2>/dev/null) >"$tmp/gv.txt" 2>&1 &&
      ok "Khronos glTF validator: $(tr '\n' ' ' <"$tmp/gv.txt" | sed "s|$tmp/set/gltf/||g")" || bad "glTF validator: $(cat "$tmp/gv.txt")"
  else
    if [ "${CI:-}" = true ] || [ "${FACESTUDY_REQUIRE_REFERENCES:-}" = 1 ]; then
      bad "the Khronos glTF validator is not installed at $gv (scripts/setup-debian.sh installs it)"
    else
      echo "skip: the Khronos glTF validator is not installed at $gv (scripts/setup-debian.sh installs it)"
    fi
  fi
  expect_bad_input "AU missing from the scan model" "$tmp/set2" "scan: the scan model has no shape for AU11" -- \
    "$fs" stimuli --basis "$A/mocap/basis" --takes "$tmp/two" --model "$A/scan" --aus AU01,AU11,AU45 --out "$tmp/set2" --quiet
  expect_bad_input "scan meshes of differing topology" "$tmp/set3" "AU12.obj: .*triangles, but neutral.obj has" -- \
    "$fs" stimuli --basis "$A/mocap/basis" --takes "$tmp/two" --model "$tmp/topo" --out "$tmp/set3" --quiet
  expect_bad_input "unwritable output folder" "" "/proc/facestudy-set: cannot be created" -- \
    "$fs" stimuli --basis "$A/mocap/basis" --takes "$tmp/two" --model "$A/scan" --out /proc/facestudy-set --quiet
  __EGL_VENDOR_LIBRARY_FILENAMES=/nonexistent.json expect_bad_input "no EGL display" "$tmp/set4" "EGL: no EGL display.*apt-get install" -- \
    "$fs" stimuli --basis "$A/mocap/basis" --takes "$tmp/two" --model "$A/scan" --out "$tmp/set4" --quiet
  # A third technique beside the paper's two (tests/cli/cli_techniques.sh).
  source "$(dirname "${BASH_SOURCE[0]}")/cli_techniques.sh"
  source "$(dirname "${BASH_SOURCE[0]}")/cli_shards.sh"
  source "$(dirname "${BASH_SOURCE[0]}")/cli_gaze.sh"
fi

# --- simulated participants, the session store, exports (on the two-take set above)
if [ -f "$tmp/set/manifest.json" ]; then
  cat >"$tmp/two.toml" <<'TOML'
[study]
name = "two"
blocks = 2
seed = 5

[pairs]
expressions = ["happy", "agreement_yes"]

[display]
refresh_hz = 60
movie_fps = 30
TOML
  "$fs" simulate --protocol "$tmp/two.toml" --stimuli "$tmp/set" --study "$tmp/ref" --participants 600 --seed 9 >"$tmp/sim.txt" &&
    grep -q "SIMULATED" "$tmp/sim.txt" && ok "simulate: $(head -1 "$tmp/sim.txt")" || bad "simulate"
  # Killed at random moments and resumed, the study holds the same data as one uninterrupted run.
  kills=0
  for i in $(seq 1 25); do
    "$fs" simulate --protocol "$tmp/two.toml" --stimuli "$tmp/set" --study "$tmp/killed" --participants 600 --seed 9 >/dev/null 2>&1 &
    pid=$!
    sleep "0.0$(( (RANDOM % 9) + 1 ))"
    kill -9 $pid 2>/dev/null
    wait $pid 2>/dev/null
    [ $? -eq 137 ] && kills=$((kills + 1))  # killed, not already finished
  done
  "$fs" simulate --protocol "$tmp/two.toml" --stimuli "$tmp/set" --study "$tmp/killed" --participants 600 --seed 9 >/dev/null
  "$fs" export --study "$tmp/ref" --out "$tmp/ref_out" >/dev/null && "$fs" export --study "$tmp/killed" --out "$tmp/killed_out" >/dev/null
  # A run that finished before its kill would test nothing: at least one kill must land.
  derived=derivatives/facestudy  # where the export keeps trials.csv (BIDS derivatives)
  if [ "$kills" -ge 1 ] && cmp -s "$tmp/ref_out/$derived/trials.csv" "$tmp/killed_out/$derived/trials.csv" &&
     cmp -s "$tmp/ref_out/$derived/participants.csv" "$tmp/killed_out/$derived/participants.csv" &&
     cmp -s "$tmp/ref_out/participants.tsv" "$tmp/killed_out/participants.tsv" &&
     [ "$(wc -l <"$tmp/ref_out/$derived/trials.csv")" -eq $((600 * 4 + 1)) ]; then
    ok "kill -9 ($kills kills) then resume: same trials, none lost or duplicated"
  else
    bad "kill -9 resume: $kills kills; exports differ ($(wc -l <"$tmp/killed_out/$derived/trials.csv") lines)"
  fi
  # A study on read-only media: export reads it without writing (a tmpfs remounted
  # read-only, as root).
  if [ "$(id -u)" = 0 ] && mkdir -p "$tmp/ro" && mount -t tmpfs -o size=4m tmpfs "$tmp/ro" 2>/dev/null; then
    cp -r "$tmp/ref" "$tmp/ro/study" && mount -o remount,ro "$tmp/ro" &&
      "$fs" export --study "$tmp/ro/study" --out "$tmp/ro_out" >/dev/null &&
      cmp -s "$tmp/ref_out/$derived/trials.csv" "$tmp/ro_out/$derived/trials.csv" &&
      ok "export of a study on read-only media: the same trials" || bad "export from read-only media failed"
    umount "$tmp/ro"
  else
    echo "skip: read-only media (needs root for a tmpfs)"
  fi
  [ -f "$tmp/ref_out/sub-S001/beh/sub-S001_task-two_beh.tsv" ] && [ -f "$tmp/ref_out/dataset_description.json" ] &&
    ok "BIDS export" || bad "BIDS export: $(ls "$tmp/ref_out" | head -3)"
  # The export is a valid BIDS dataset for the BIDS validator (npm bids-validator 1.15).
  verdict=$(bash "$tools/bids_validate.sh" "$tmp/ref_out" "$tmp/bidsv_ref")
  case $? in
    0) ok "$verdict" ;;
    77) echo "skip: the BIDS validator ($verdict)" ;;
    *) bad "BIDS validator: $verdict" ;;
  esac
  "$fs" analyze --study "$tmp/ref" --out "$tmp/ref_analysis" --no-mixed-model >/dev/null && [ -s "$tmp/ref_analysis/report.html" ] &&
    ok "analyze --study reads the session store" || bad "analyze --study"
  # The report in a real browser: figures load as images of their own, fit the page.
  verdict=$(bash "$tools/check_report_render.sh" "$tmp/ref_analysis/report.html" "$tmp/report.png")
  case $? in
    0) ok "report.html in headless chromium: $verdict" ;;
    77) echo "skip: report.html not opened in a browser ($verdict)" ;;
    *) bad "report.html in headless chromium: $verdict" ;;
  esac
  # A manifest with a value of the wrong type is one line naming the file and the key.
  mkdir -p "$tmp/badset" && cp "$tmp/set"/*.mp4 "$tmp/badset/" &&
    sed '0,/"head_speed_mm_s": [0-9.e+-]*/s//"head_speed_mm_s": "fast"/' "$tmp/set/manifest.json" >"$tmp/badset/manifest.json"
  "$fs" simulate --protocol "$tmp/two.toml" --stimuli "$tmp/badset" --study "$tmp/badstudy" --participants 2 >/dev/null 2>"$tmp/badset.err"
  [ $? -eq 2 ] && grep -q 'manifest.json: expressions\[0\].head_speed_mm_s: is a string, not a number' "$tmp/badset.err" &&
    [ "$(wc -l <"$tmp/badset.err")" -eq 1 ] && [ ! -e "$tmp/badstudy" ] &&
    ok "simulate on a corrupt manifest: $(cat "$tmp/badset.err")" || bad "corrupt manifest: $(cat "$tmp/badset.err")"
  "$fs" power --protocol "$tmp/two.toml" --stimuli "$tmp/set" --participants 10:20:10 --simulations 300 --out "$tmp/power" >"$tmp/power.txt" &&
    [ "$(wc -l <"$tmp/power/power.csv")" -eq 3 ] && [ -s "$tmp/power/power.png" ] && grep -q SIMULATED "$tmp/power.txt" &&
    ok "power: $(tail -3 "$tmp/power.txt" | head -1)" || bad "power"
  # Numbers that size work are bounded: these ran forever, or were accepted below 1.
  source "$(dirname "${BASH_SOURCE[0]}")/cli_observer.sh"
  expect_bad_input "power: a range of 2e9 sizes" "$tmp/power_huge" "'10:2000000000:1' is not FROM:TO:STEP" -- \
    "$fs" power --protocol "$tmp/two.toml" --stimuli "$tmp/set" --participants 10:2000000000:1 --out "$tmp/power_huge"
  expect_bad_input "demo: a negative participant count" "$tmp/demo_neg" "--participants: -1 is not in 2 to 1000" -- \
    "$fs" demo --participants -1 --out "$tmp/demo_neg"
  printf '[study]\nname = "x"\nblocks = 2\nspeed = 3\n[pairs]\nfrom_manifest = true\n' >"$tmp/badkey.toml"
  expect_bad_input "unknown protocol key" "$tmp/s1" "badkey.toml:4: unknown key 'speed' in \\[study\\]" -- \
    "$fs" simulate --protocol "$tmp/badkey.toml" --stimuli "$tmp/set" --study "$tmp/s1"
  sed 's/refresh_hz = 60/refresh_hz = 75/' "$tmp/two.toml" >"$tmp/ratio.toml"
  expect_bad_input "refresh/fps not an integer" "$tmp/s2" "ratio.toml:10: refresh_hz 75 is not an integer multiple" -- \
    "$fs" simulate --protocol "$tmp/ratio.toml" --stimuli "$tmp/set" --study "$tmp/s2"
  sed 's/blocks = 2/blocks = 3/' "$tmp/two.toml" >"$tmp/odd.toml"
  expect_bad_input "pairs not counterbalanceable" "$tmp/s3" "odd.toml:3: pairs cannot be counterbalanced over 3 blocks" -- \
    "$fs" simulate --protocol "$tmp/odd.toml" --stimuli "$tmp/set" --study "$tmp/s3"
  cp -r "$tmp/set" "$tmp/set_missing" && rm "$tmp/set_missing/happy_B.mp4"
  expect_bad_input "missing movie" "$tmp/s4" "happy_B.mp4: movie of 'happy' is missing" -- \
    "$fs" simulate --protocol "$tmp/two.toml" --stimuli "$tmp/set_missing" --study "$tmp/s4"
fi

# --- a lab's own movies, N conditions (tests/cli/cli_own_movies.sh)
source "$(dirname "${BASH_SOURCE[0]}")/cli_own_movies.sh"

# --- the presenter in a real window under Xvfb (tests/cli/cli_window.sh)
source "$(dirname "${BASH_SOURCE[0]}")/cli_window.sh"

# --- analysis of a trial table, with the paper's protocol for its plan
mkdir -p "$tmp/study"
python3 "$tools/make_trials.py" "$tmp/study" --participants 19 --seed 3
if "$fs" analyze --trials "$tmp/study/trials.csv" --participants "$tmp/study/participants.csv" \
    --metrics "$tmp/study/metrics.csv" --protocol "$protocols/curio2006.toml" \
    --out "$tmp/study/out" >"$tmp/analyze.txt"; then
  python3 - "$tmp/study/out/results.json" <<'PY' && ok "analyze: results.json, report.html, figures" || bad "analyze results"
import json, os, sys
d = json.load(open(sys.argv[1]))
assert len(d["expressions"]) == 12
assert set(d["expressions"][0]) >= {"expression", "n", "mean", "sem", "t", "df", "p", "p_holm", "cohen_d"}
assert set(d["rm_anova"]) >= {"F", "df1", "df2", "p", "mauchly_W", "mauchly_p", "gg_epsilon", "hf_epsilon", "p_gg", "p_hf"}
assert (d["rm_anova"]["df1"], d["rm_anova"]["df2"]) == (11, 198)
pairs = {(c["x"], c["y"]) for c in d["correlations"]}
assert {("preference", "head_speed_mm_s"), ("male", "exp_games"), ("exp_animated_movies", "preference")} <= pairs
assert (d["block_trend"]["df1"], d["block_trend"]["df2"]) == (1, 11)
out = os.path.dirname(sys.argv[1])
for f in ["report.html", "report.md", "figure6.svg", "figure6.png", "preference_scores.csv"]:
    assert os.path.getsize(os.path.join(out, f)) > 500, f
PY
  grep -q "RM ANOVA, expression" "$tmp/analyze.txt" && ok "analyze prints the paper-versus-ours table" || bad "analyze table"
else
  bad "analyze: $(head -3 "$tmp/analyze.txt")"
fi
cut -d, -f1-5 "$tmp/study/trials.csv" >"$tmp/study/short.csv"
expect_bad_input "trials missing columns" "$tmp/study/out2" "short.csv:1: missing columns: response, chose_a, rt_s" -- \
  "$fs" analyze --trials "$tmp/study/short.csv" --out "$tmp/study/out2"
sed '5s/,left,/,up,/' "$tmp/study/trials.csv" >"$tmp/study/side.csv"
expect_bad_input "unknown a_side value" "$tmp/study/out3" "side.csv:5: a_side 'up' is not left or right" -- \
  "$fs" analyze --trials "$tmp/study/side.csv" --out "$tmp/study/out3"

echo "$pass passed, $fail failed"
[ $fail -eq 0 ]
