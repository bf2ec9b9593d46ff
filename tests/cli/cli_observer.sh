# The observer model's commands (sourced by cli_test.sh inside its two-take block: it
# uses $fs, $tmp, $tmp/set, $tmp/two.toml and the helpers ok, bad, expect_bad_input).
# fit writes an observer TOML that check and simulate read back; bad files get one line.
if "$fs" observer fit --protocol "$tmp/two.toml" --stimuli "$tmp/set" --participants 8 --studies 20 \
    --evaluations 40 --out "$tmp/observer.toml" >"$tmp/ofit.txt" 2>"$tmp/ofit.err" &&
  grep -q "^\[preference\]" "$tmp/observer.toml" && grep -q "of the paper's values lie inside" "$tmp/ofit.txt"; then
  ok "observer fit: $(head -1 "$tmp/ofit.txt")"
else
  bad "observer fit: $(tail -2 "$tmp/ofit.err")"
fi
"$fs" observer check --protocol "$tmp/two.toml" --stimuli "$tmp/set" --participants 8 --studies 20 \
  --observer "$tmp/observer.toml" >"$tmp/ocheck.txt" && [ "$(grep -c . "$tmp/ocheck.txt")" -eq 11 ] &&
  ok "observer check --observer: $(tail -1 "$tmp/ocheck.txt")" || bad "observer check"
# simulate with the written model equals simulate with its values as flags.
intercept=$(sed -n 's/^intercept = //p' "$tmp/observer.toml")
printf '[preference]\nintercept = %s\n' "$intercept" >"$tmp/only_intercept.toml"
"$fs" simulate --protocol "$tmp/two.toml" --stimuli "$tmp/set" --study "$tmp/obs_file" --participants 5 \
  --observer "$tmp/only_intercept.toml" >"$tmp/obs_file.txt" &&
  "$fs" simulate --protocol "$tmp/two.toml" --stimuli "$tmp/set" --study "$tmp/obs_flag" --participants 5 \
    --intercept "$intercept" >"$tmp/obs_flag.txt" &&
  [ "$(head -1 "$tmp/obs_file.txt")" = "$(head -1 "$tmp/obs_flag.txt")" ] &&
  ok "simulate --observer equals the same value as a flag: $(head -1 "$tmp/obs_file.txt")" ||
  bad "simulate --observer: $(head -1 "$tmp/obs_file.txt") / $(head -1 "$tmp/obs_flag.txt")"
printf '[preference]\nintercept = 0.1\nspeed = 2\n' >"$tmp/bad_observer.toml"
expect_bad_input "observer file with an unknown key" "$tmp/obs_bad" "bad_observer.toml:3: unknown key 'speed' in \\[preference\\]" -- \
  "$fs" simulate --protocol "$tmp/two.toml" --stimuli "$tmp/set" --study "$tmp/obs_bad" --observer "$tmp/bad_observer.toml"
printf '[preference]\nlapse = 2\n' >"$tmp/bad_lapse.toml"
expect_bad_input "observer file with a lapse over 1" "" "bad_lapse.toml:2: 'lapse' = 2.000000 is out of range" -- \
  "$fs" observer check --protocol "$tmp/two.toml" --stimuli "$tmp/set" --observer "$tmp/bad_lapse.toml"
expect_bad_input "observer fit without --out" "" "--out is required" -- \
  "$fs" observer fit --protocol "$tmp/two.toml" --stimuli "$tmp/set"
