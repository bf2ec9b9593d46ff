# Sourced by cli_test.sh: the worked example of a lab's own movies (examples/own_movies/)
# end to end on the two-take set, and each bad conditions table or design. Uses $fs, $tmp,
# ok, bad and expect_bad_input of cli_test.sh.
if [ -f "$tmp/set/manifest.json" ]; then
  ex="$(dirname "${BASH_SOURCE[0]}")/../../examples/own_movies"
  own="$tmp/own"
  if bash "$ex/make_movies.sh" "$tmp/set" "$own" "$fs" >/dev/null &&
     "$fs" import --conditions "$own/conditions.csv" --transcode --size 480x640 --out "$own/set" --quiet >"$own/import.txt" &&
     "$fs" plan --protocol "$ex/own_movies.toml" --stimuli "$own/set" >"$own/plan.txt" &&
     "$fs" simulate --protocol "$ex/own_movies.toml" --stimuli "$own/set" --study "$own/study" --participants 40 \
       --worth ours=0.8 --worth lowres=-0.8 >/dev/null &&
     "$fs" export --study "$own/study" --out "$own/export" >/dev/null &&
     "$fs" analyze --study "$own/study" --out "$own/analysis" >/dev/null; then
    python3 - "$own" <<'PY' && ok "own movies: import (6 re-encoded), plan, simulate, export, analyze ranks ours > baseline > lowres" || bad "own movies outputs"
import csv, json, os, sys
d = sys.argv[1]
m = json.load(open(os.path.join(d, "set", "manifest.json")))
assert m["schema"] == 2 and m["conditions"] == ["ours", "baseline", "lowres"], m["conditions"]
for e in m["expressions"]:
    assert set(e["movies"]) == {"ours", "baseline", "lowres"} and len(e["sha256"]) == 3
    assert e["condition_covariates"]["source_pixels"]["lowres"] == 76800
plan = open(os.path.join(d, "plan.txt")).read()
assert "trials per participant: 12" in plan and "within blocks yes" in plan, plan
rows = list(csv.DictReader(open(os.path.join(d, "export", "derivatives", "facestudy", "trials.csv"))))
assert len(rows) == 40 * 12
seen = {(r["condition_a"], r["condition_b"]) for r in rows}
assert seen == {("ours", "baseline"), ("ours", "lowres"), ("baseline", "lowres")}, seen
beh = os.path.join(d, "export", "sub-S01", "beh", "sub-S01_task-ownmovies_beh")
side = json.load(open(beh + ".json"))
assert side["Design"]["conditions"] == ["ours", "baseline", "lowres"], side["Design"]
assert set(side["left_condition"]["Levels"]) == {"ours", "baseline", "lowres"}
shown = list(csv.DictReader(open(beh + ".tsv"), delimiter="\t"))
assert all({r["left_condition"], r["right_condition"]} == {r["condition_a"], r["condition_b"]} and
           r["chosen_condition"] == (r["condition_a"] if r["chose_a"] == "1" else r["condition_b"])
           for r in shown), shown[0]
r = json.load(open(os.path.join(d, "analysis", "results.json")))["conditions"]
w = {x["condition"]: x["bt_log_worth"] for x in r["worths"]}
assert w["ours"] == 0 and w["ours"] > w["baseline"] > w["lowres"], w
assert r["bradley_terry"]["status"] == "converged"
for f in ("preference_matrix.png", "worths.png", "pairwise.csv", "worths.csv", "report.html"):
    assert os.path.getsize(os.path.join(d, "analysis", f)) > 200, f
PY
    verdict=$(bash "$(dirname "${BASH_SOURCE[0]}")/../tools/bids_validate.sh" "$own/export" "$tmp/bidsv_own")
    case $? in
      0) ok "own movies, three conditions: $verdict" ;;
      77) echo "skip: the BIDS validator ($verdict)" ;;
      *) bad "own movies, BIDS validator: $verdict" ;;
    esac
  else
    bad "own movies: $(tail -2 "$own/import.txt" 2>/dev/null)"
  fi
  # Bad conditions tables: one line naming the table and the line, exit 2, nothing written.
  if [ -f "$own/movies/happy_ours.mp4" ]; then
    m="$own/movies"
    printf 'item,movie\nhappy,%s\n' "$m/happy_ours.mp4" >"$tmp/c_col.csv"
    expect_bad_input "import: a missing column" "$tmp/i1" "c_col.csv:1: missing columns: condition" -- \
      "$fs" import --conditions "$tmp/c_col.csv" --out "$tmp/i1" --quiet
    printf 'item,condition,movie\nhappy,a,%s\nhappy,b,%s\n' "$m/happy_ours.mp4" "$m/nope.mp4" >"$tmp/c_abs.csv"
    expect_bad_input "import: an absent movie" "$tmp/i2" "c_abs.csv:3: movie '.*nope.mp4' is absent" -- \
      "$fs" import --conditions "$tmp/c_abs.csv" --out "$tmp/i2" --quiet
    printf 'item,condition,movie\nhappy,a,%s\nhappy,b,%s\n' "$m/happy_ours.mp4" "$own/conditions.csv" >"$tmp/c_nm.csv"
    expect_bad_input "import: a file that is no movie" "$tmp/i3" "c_nm.csv:3: movie .* is not a movie" -- \
      "$fs" import --conditions "$tmp/c_nm.csv" --out "$tmp/i3" --quiet
    printf 'item,condition,movie\nhappy,a,%s\nhappy,a,%s\n' "$m/happy_ours.mp4" "$m/happy_baseline.mp4" >"$tmp/c_dup.csv"
    expect_bad_input "import: two rows of one item and condition" "$tmp/i4" "c_dup.csv:3: repeats item 'happy' in condition 'a'" -- \
      "$fs" import --conditions "$tmp/c_dup.csv" --out "$tmp/i4" --quiet
    printf 'item,condition,movie\nhappy,a,%s\nsad,b,%s\n' "$m/happy_ours.mp4" "$m/happy_baseline.mp4" >"$tmp/c_one.csv"
    expect_bad_input "import: an item with one condition" "$tmp/i5" "c_one.csv:2: item 'happy' has one condition only" -- \
      "$fs" import --conditions "$tmp/c_one.csv" --out "$tmp/i5" --quiet
    expect_bad_input "import: movies that disagree, without --transcode" "$tmp/i6" "conditions.csv:4: .*disagrees with .*--transcode" -- \
      "$fs" import --conditions "$own/conditions.csv" --out "$tmp/i6" --quiet
    expect_bad_input "import: a frame rate that cannot be mapped" "$tmp/i7" "conditions.csv:2: .*cannot be mapped exactly onto 25 fps" -- \
      "$fs" import --conditions "$own/conditions.csv" --transcode --fps 25 --out "$tmp/i7" --quiet
    expect_bad_input "import: a size that is no WxH" "$tmp/i8" "--size: '480' is not WxH" -- \
      "$fs" import --conditions "$own/conditions.csv" --transcode --size 480 --out "$tmp/i8" --quiet
    sed 's/pairs = "all"/pairs = [["ours", "hybrid"]]/' "$ex/own_movies.toml" >"$tmp/d_cond.toml"
    expect_bad_input "design: a condition the set lacks" "$tmp/d1" "d_cond.toml:11: \\[design\\] names the condition 'hybrid'" -- \
      "$fs" simulate --protocol "$tmp/d_cond.toml" --stimuli "$own/set" --study "$tmp/d1"
    sed 's/blocks = 2/blocks = 3/' "$ex/own_movies.toml" >"$tmp/d_odd.toml"
    expect_bad_input "design: blocks that cannot be balanced" "$tmp/d2" "d_odd.toml:5: .*the smallest block count that can is 4" -- \
      "$fs" plan --protocol "$tmp/d_odd.toml" --stimuli "$own/set"
    trials=$(ls "$own/export/derivatives/facestudy/trials.csv" "$own/export/trials.csv" 2>/dev/null | head -1)
    if [ -n "$trials" ] && "$fs" power --protocol "$ex/own_movies.toml" --stimuli "$own/set" --pilot "$trials" \
         --participants 5:20:5 --simulations 200 --out "$own/power" >"$own/power.txt"; then
      python3 -c 'import csv,sys; r=list(csv.DictReader(open(sys.argv[1]))); sys.exit(0 if len(r)==4 and float(r[-1]["ours_vs_lowres"])>=float(r[0]["ours_vs_lowres"]) else 1)' "$own/power/power.csv" &&
        ok "power --pilot: $(head -1 "$own/power.txt")" || bad "power --pilot table"
      # The observer fitted to the pilot, written beside the power, read back: the simulated
      # ranking has its order (the example's worths: ours > baseline > lowres).
      python3 -c 'import sys,tomllib; w=tomllib.load(open(sys.argv[1],"rb"))["worth"]; sys.exit(0 if w["ours"]==0 and w["ours"]>w["baseline"]>w["lowres"] else 1)' "$own/power/observer.toml" &&
        "$fs" simulate --protocol "$ex/own_movies.toml" --stimuli "$own/set" --study "$tmp/from_pilot" \
          --observer "$own/power/observer.toml" --participants 20 >/dev/null &&
        "$fs" power --protocol "$ex/own_movies.toml" --stimuli "$own/set" --observer "$own/power/observer.toml" \
          --participants 5:20:5 --simulations 200 --out "$tmp/power_obs" >"$tmp/power_obs.txt" &&
        python3 -c 'import csv,sys; r=list(csv.DictReader(open(sys.argv[1]))); sys.exit(0 if len(r)==4 and "ours_vs_lowres" in r[0] else 1)' "$tmp/power_obs/power.csv" &&
        ok "power --pilot writes the fitted observer; simulate and power --observer read it ($(grep -m1 '^bias_sd' "$own/power/observer.toml"))" ||
        bad "the pilot's observer.toml: $(tail -2 "$tmp/power_obs.txt" 2>/dev/null)"
      (head -1 "$trials"; grep -m 12 "^S01," "$trials") >"$tmp/pilot1.csv"
      expect_bad_input "power: a pilot of one participant" "$tmp/pw1" "pilot1.csv: holds 1 participant" -- \
        "$fs" power --protocol "$ex/own_movies.toml" --stimuli "$own/set" --pilot "$tmp/pilot1.csv" --out "$tmp/pw1"
      grep -v lowres "$trials" >"$tmp/pilot2.csv"
      expect_bad_input "power: a pilot without a pair of the design" "$tmp/pw2" "pilot2.csv: has no trial of ours against lowres" -- \
        "$fs" power --protocol "$ex/own_movies.toml" --stimuli "$own/set" --pilot "$tmp/pilot2.csv" --out "$tmp/pw2"
    else
      bad "power --pilot: $(tail -1 "$own/power.txt" 2>/dev/null)"
    fi
    expect_bad_input "simulate: a worth of no condition" "$tmp/d3" "--worth: 'hybrid' is no condition of the design" -- \
      "$fs" simulate --protocol "$ex/own_movies.toml" --stimuli "$own/set" --study "$tmp/d3" --worth hybrid=1
  fi
fi
