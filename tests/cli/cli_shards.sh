# A stimulus set rendered in three shards and merged is, byte for byte, the set one run
# renders (sourced by cli_test.sh in its stimulus block: $fs, $tmp, $A and the helpers).
mkdir -p "$tmp/three"
cp "$A/mocap/takes/happy.c3d" "$A/mocap/takes/agreement_yes.c3d" "$A/mocap/takes/sad.c3d" "$tmp/three/"
three=(--basis "$A/mocap/basis" --takes "$tmp/three" --model "$A/scan" --quiet)
if "$fs" stimuli "${three[@]}" --out "$tmp/three_whole" >/dev/null 2>&1; then
  shards_ok=1
  for k in 1 2 3; do
    "$fs" stimuli "${three[@]}" --shard "$k/3" --out "$tmp/shard$k" >"$tmp/shard$k.txt" 2>&1 || shards_ok=0
  done
  if [ $shards_ok = 1 ] && [ ! -e "$tmp/shard1/manifest.json" ] && [ -f "$tmp/shard1/shard.json" ] &&
    "$fs" stimuli merge "$tmp/shard3" "$tmp/shard1" "$tmp/shard2" --out "$tmp/three_merged" >"$tmp/merge.txt" &&
    diff -r "$tmp/three_whole" "$tmp/three_merged" >"$tmp/merge.diff"; then
    ok "stimuli --shard K/3 and merge: byte for byte the set of one run ($(find "$tmp/three_merged" -type f | wc -l) files; $(head -1 "$tmp/merge.txt"))"
  else
    bad "shards and merge: $(head -3 "$tmp/merge.diff" 2>/dev/null) $(tail -1 "$tmp/shard1.txt")"
  fi
  python3 -c 'import json,sys; sys.exit(0 if json.load(open(sys.argv[1])).get("eyes") == "none" else 1)' "$tmp/three_whole/manifest.json" &&
    ok "stimuli on marker takes without gaze: the paper's eyes (none)" || bad "eyes of the marker set"
  expect_bad_input "merge without a shard" "$tmp/merged_bad1" "shard 2 of 3 is missing from the merge" -- \
    "$fs" stimuli merge "$tmp/shard1" "$tmp/shard3" --out "$tmp/merged_bad1"
  expect_bad_input "merge with a shard twice" "$tmp/merged_bad2" "is shard 1 again" -- \
    "$fs" stimuli merge "$tmp/shard1" "$tmp/shard1" "$tmp/shard2" "$tmp/shard3" --out "$tmp/merged_bad2"
  expect_bad_input "merge of a stimulus set, not a shard" "$tmp/merged_bad3" "is not a stimulus shard" -- \
    "$fs" stimuli merge "$tmp/three_whole" --out "$tmp/merged_bad3"
  expect_bad_input "more shards than takes" "$tmp/shard_bad1" "4 shards of .*three, which has 3 takes" -- \
    "$fs" stimuli "${three[@]}" --shard 4/4 --out "$tmp/shard_bad1"
  expect_bad_input "a shard index past the count" "$tmp/shard_bad2" "--shard: '4/3' is not K/N" -- \
    "$fs" stimuli "${three[@]}" --shard 4/3 --out "$tmp/shard_bad2"
else
  bad "stimuli on three takes"
fi
