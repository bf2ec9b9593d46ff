#include "runner/schedule/design_summary.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <tuple>

#include "facestudy/common/number_text.h"
#include "facestudy/formats/stimulus_manifest.h"
#include "runner/schedule/schedule.h"

namespace facestudy::schedule {

namespace {

// The balance of one schedule: {over blocks, within blocks}.
std::pair<bool, bool> Balance(const protocol::Protocol& p, const std::vector<PlannedTrial>& s) {
  std::map<std::tuple<std::string, std::string, std::string>, int> left;  // item, a, b
  std::map<std::tuple<int, std::string, std::string>, std::pair<int, int>> block;
  for (const auto& t : s) {
    if (!t.catch_kind.empty()) continue;  // catch trials are not the design's pairs
    left[{t.expression, t.condition_a, t.condition_b}] += t.a_left;
    auto& b = block[{t.block, t.condition_a, t.condition_b}];
    b.first += t.a_left, ++b.second;
  }
  bool over = left.size() == p.pairs.size(), within = true;
  for (const auto& [k, n] : left) over &= n * 2 == p.blocks;
  for (const auto& [k, b] : block)
    within &= b.first == b.second / 2 || b.first == (b.second + 1) / 2;
  return {over, within};
}

std::string Minutes(double s) {
  char b[64];
  std::snprintf(b, sizeof b, "%.1f min", s / 60);
  return b;
}

}  // namespace

DesignSummary SummarizeDesign(const protocol::Protocol& p) {
  DesignSummary d;
  d.kind = p.design.kind, d.question = p.design.question;
  if (p.design.xab()) d.layout = p.design.layout;
  d.condition_pairs = p.condition_pairs;
  for (const auto& [a, b] : p.condition_pairs)
    for (const std::string* c : {&a, &b})
      if (std::find(d.conditions.begin(), d.conditions.end(), *c) == d.conditions.end())
        d.conditions.push_back(*c);
  std::vector<std::string> items;
  for (const auto& pair : p.pairs)
    if (std::find(items.begin(), items.end(), pair.expression) == items.end())
      items.push_back(pair.expression);
  d.items = static_cast<int>(items.size());
  d.blocks = p.blocks;
  d.trials_per_block = static_cast<int>(p.pairs.size());
  d.catch_per_block = p.catch_trials.per_block;
  if (d.catch_per_block > 0) d.catch_kind = p.catch_trials.kind;
  d.trials_per_participant = (d.trials_per_block + d.catch_per_block) * p.blocks;
  d.trials_per_condition_pair = d.items * p.blocks;
  d.rule = ScheduleRule(p);
  const formats::StimulusManifest m = formats::ReadStimulusManifest(p.stimuli / "manifest.json");
  double sum = 0;
  for (const auto& pair : p.pairs)
    if (const auto* e = m.Find(pair.expression)) {
      const double s = std::isfinite(e->duration_s) ? e->duration_s
                       : e->frames > 0              ? e->frames / static_cast<double>(m.fps)
                                                    : 0;
      sum += s;
    }
  d.mean_clip_s = p.pairs.empty() ? 0 : sum / static_cast<double>(p.pairs.size());
  d.session_s = d.mean_clip_s * d.trials_per_participant;
  std::tie(d.balanced_over_blocks, d.balanced_within_blocks) = Balance(p, MakeSchedule(p, "P01"));
  if (!p.design.ratings()) return d;
  d.reference = p.design.reference;
  if (p.design.mushra() && !p.pairs.empty())
    for (const auto& h : p.pairs.front().hidden) d.rated.push_back(h.first);
  else
    for (const auto& c : p.condition_pairs) d.rated.push_back(c.first);
  for (const protocol::Question& q : p.design.questions)
    d.questions.push_back(q.id + " (" +
                          (q.scale.kind == "slider"
                               ? "a slider from " + NumberText("%g", q.scale.min) + " to " +
                                     NumberText("%g", q.scale.max)
                               : std::to_string(q.scale.points) + " points, " +
                                     q.scale.labels.front() + " to " + q.scale.labels.back()) +
                          ")");
  return d;
}

std::string DesignSummary::RatingReport() const {
  std::string o = "kind: " + kind +
                  (kind == "acr"   ? " (one clip at a time, then its rating)"
                   : kind == "dcr" ? " (the reference, then the clip, then the rating of its "
                                     "impairment against it)"
                                   : " (the labelled reference and the hidden clips at once, "
                                     "looping together, each rated)") +
                  "\n" + (kind == "mushra" ? "hidden clips: " : "conditions rated: ");
  for (size_t k = 0; k < rated.size(); ++k) o += (k ? ", " : "") + rated[k];
  if (!reference.empty()) o += "\nreference: " + reference;
  o += "\nquestions: ";
  for (size_t k = 0; k < questions.size(); ++k) o += (k ? "; " : "") + questions[k];
  char b[512];
  std::snprintf(b, sizeof b,
                "\nitems: %d, blocks: %d\ntrials per block: %d (%s)\ntrials per participant: "
                "%d, in an order shuffled per participant; clips have no side\n",
                items, blocks, trials_per_block,
                kind == "mushra" ? "every item once" : "every item in every condition rated",
                trials_per_participant);
  o += b;
  std::snprintf(b, sizeof b, "mean clip: %.2f s; session: at least %s (%s)\n", mean_clip_s,
                Minutes(session_s).c_str(),
                kind == "mushra" ? "each trial's clips played through once"
                : kind == "dcr"  ? "each clip played once, and its reference"
                                 : "each clip played once");
  return o + b;
}

std::string DesignSummary::Report() const {
  if (!rated.empty()) return RatingReport();
  std::string o = "kind: " + kind +
                  (kind == "xab" ? " (the item's reference clip and two candidates, " + layout + ")"
                                 : " (two conditions of one item side by side)") +
                  (question.empty() ? "" : "; question: \"" + question + "\"") + "\nconditions: ";
  for (size_t k = 0; k < conditions.size(); ++k) o += (k ? ", " : "") + conditions[k];
  o += "\npairs of conditions (" + std::to_string(condition_pairs.size()) + "): ";
  for (size_t k = 0; k < condition_pairs.size(); ++k)
    o += (k ? ", " : "") + condition_pairs[k].first + " / " + condition_pairs[k].second;
  char b[512];
  std::snprintf(b, sizeof b,
                "\nitems: %d, blocks: %d\ntrials per block: %d (every item in every pair of "
                "conditions)\ntrials per participant: %d\ntrials per pair of conditions: %d "
                "(items x blocks), each condition on the left in half of them\n",
                items, blocks, trials_per_block, trials_per_participant, trials_per_condition_pair);
  o += b;
  if (catch_per_block > 0)
    o += "catch trials: " + std::to_string(catch_per_block) + " in every block besides (" +
         (catch_kind == protocol::kFrozenCondition
              ? "a clip against the same clip frozen on its first frame; the moving one is right"
          : catch_kind == protocol::kOffsetCondition
              ? "a clip against the same clip with its pictures 400 ms behind its sound; the "
                "one in sync is right"
              : "a candidate identical to the reference; it is right") +
         "), counted in the trials per participant and left out of the analysis\n";
  o += std::string("sides: ") +
       (rule == 1 ? "schedule 1 (the paper's): each pair's first condition on the left in a "
                    "random half of the blocks"
                  : "schedule 2: balanced over blocks and within every block") +
       "; checked on P01's schedule: over blocks " + (balanced_over_blocks ? "yes" : "NO") +
       ", within blocks " + (balanced_within_blocks ? "yes" : "no") + "\n";
  std::snprintf(b, sizeof b,
                "mean clip: %.2f s; session: at least %s (each pair played once; "
                "clips loop until the answer)\n",
                mean_clip_s, Minutes(session_s).c_str());
  return o + b;
}

}  // namespace facestudy::schedule
