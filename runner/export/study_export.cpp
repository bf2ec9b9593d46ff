#include "runner/export/study_export.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <map>
#include <nlohmann/json.hpp>

#include "facestudy/common/atomic_output.h"
#include "facestudy/common/csv.h"
#include "facestudy/common/names.h"
#include "facestudy/formats/study_tables.h"

namespace facestudy::exporting {

namespace fs = std::filesystem;

namespace {

// An answer as a number, NaN when empty or not a number.
double AnswerNumber(const std::map<std::string, std::string>& answers, const char* key) {
  const auto it = answers.find(key);
  if (it == answers.end() || it->second.empty()) return std::nan("");
  double v = 0;
  const std::string& t = it->second;
  const auto [p, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
  return ec == std::errc() && p == t.data() + t.size() && std::isfinite(v) ? v : std::nan("");
}

}  // namespace

study::StudyTables StudyTablesFrom(const store::StudyStore& s) {
  study::StudyTables t;
  for (const auto& r : s.Trials())
    t.trials.push_back({r.participant, r.expression, r.block, r.trial, r.a_left, r.response_left,
                        r.chose_a, r.rt_s});
  for (const auto& [id, a] : s.Answers()) {
    study::ParticipantInfo p;
    p.participant = id;
    p.gender = a.count("gender") ? a.at("gender") : "";
    p.age = AnswerNumber(a, "age");
    for (int k = 0; k < 4; ++k) p.experience[k] = AnswerNumber(a, study::kExperienceColumns[k]);
    t.participants.push_back(p);
  }
  const std::string stimuli = s.StudyValue("stimuli");
  if (!stimuli.empty() && fs::exists(fs::path(stimuli) / "manifest.json"))
    t.metrics = formats::ReadMetrics(fs::path(stimuli) / "manifest.json");
  return t;
}

int ExportStudy(const store::StudyStore& s, const fs::path& out) {
  fs::create_directories(out);
  // The ids name files: a database written by another program, or edited, must not choose
  // a path (sub-../../x).
  const std::string db = s.path();
  for (const auto& id : s.Participants()) CheckId(id, "participant id", db);
  if (!s.StudyValue("name").empty()) CheckId(s.StudyValue("name"), "study name", db);
  int files = 0;
  const study::StudyTables tables = StudyTablesFrom(s);  // superseded trials left out
  formats::WriteTrials(tables.trials, out / "trials.csv"), ++files;
  formats::WriteParticipants(tables.participants, out / "participants.csv"), ++files;
  // Per-subject preference scores: participants sorted, expressions in order of appearance.
  std::vector<std::string> ids, exprs;
  for (const auto& t : tables.trials) {
    if (std::find(ids.begin(), ids.end(), t.participant) == ids.end()) ids.push_back(t.participant);
    if (std::find(exprs.begin(), exprs.end(), t.expression) == exprs.end())
      exprs.push_back(t.expression);
  }
  std::sort(ids.begin(), ids.end());
  formats::WritePreferenceScores(formats::ScorePreferences(tables.trials, ids, exprs),
                                 out / "preference_scores.csv"),
      ++files;
  const auto all_trials = s.Trials(true);
  // BIDS-style behavioural files.
  const std::string task = s.StudyValue("name").empty() ? "preference" : s.StudyValue("name");
  const nlohmann::json sidecar = {
      {"TaskName", task},
      {"expression", {{"Description", "facial expression of the A/B pair shown"}}},
      {"block", {{"Description", "block number, from 1"}}},
      {"trial", {{"Description", "trial number in presentation order, from 1"}}},
      {"a_side",
       {{"Description", "screen side of the technique-A movie"},
        {"Levels", {{"left", "A on the left"}, {"right", "A on the right"}}}}},
      {"response",
       {{"Description", "key pressed: the side chosen as more natural"},
        {"Levels", {{"left", "left"}, {"right", "right"}}}}},
      {"chose_a",
       {{"Description", "1 if the technique-A movie was chosen"},
        {"Levels", {{"0", "chose B"}, {"1", "chose A"}}}}},
      {"response_time",
       {{"Description", "from the onset of the first frame of the trial to the key press"},
        {"Units", "s"}}},
      {"refreshes_dropped",
       {{"Description", "display refreshes that missed their deadline during the trial"}}},
      {"repeat_of",
       {{"Description",
         "n/a, or the trial number this trial repeats (a trial with dropped frames is shown "
         "again at the end of its block when the protocol says so)"}}},
      {"superseded",
       {{"Description", "1 if a later repeat replaces this trial; trials.csv leaves it out"},
        {"Levels", {{"0", "valid"}, {"1", "replaced by its repeat"}}}}}};
  for (const auto& id : s.Participants()) {
    const fs::path dir = out / ("sub-" + id) / "beh";
    fs::create_directories(dir);
    std::vector<std::vector<std::string>> tsv{{"expression", "block", "trial", "a_side", "response",
                                               "chose_a", "response_time", "refreshes_dropped",
                                               "repeat_of", "superseded"}};
    for (const auto& t : all_trials) {
      if (t.participant != id) continue;
      char rt[32] = "n/a";
      if (std::isfinite(t.rt_s)) std::snprintf(rt, sizeof rt, "%.4f", t.rt_s);
      tsv.push_back({t.expression, std::to_string(t.block), std::to_string(t.trial),
                     t.a_left ? "left" : "right", t.response_left ? "left" : "right",
                     std::to_string(t.chose_a), rt, std::to_string(t.refreshes_dropped),
                     t.repeat_of > 0 ? std::to_string(t.repeat_of) : "n/a",
                     t.superseded ? "1" : "0"});
    }
    const std::string stem = "sub-" + id + "_task-" + task + "_beh";
    WriteFileAtomically(dir / (stem + ".tsv"), FormatTsv(tsv)), ++files;
    WriteFileAtomically(dir / (stem + ".json"), sidecar.dump(2) + "\n"), ++files;
  }
  return files;
}

}  // namespace facestudy::exporting
