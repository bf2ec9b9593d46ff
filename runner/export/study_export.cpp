#include "runner/export/study_export.h"

#include <cmath>
#include <cstdio>
#include <map>
#include <nlohmann/json.hpp>

#include "facestudy/common/atomic_output.h"

namespace facestudy::exporting {

namespace fs = std::filesystem;

study::StudyTables StudyTablesFrom(const store::StudyStore& s) {
  study::StudyTables t;
  for (const auto& r : s.Trials())
    t.trials.push_back({r.participant, r.expression, r.block, r.trial, r.a_left, r.response_left,
                        r.chose_a, r.rt_s});
  for (const auto& [id, a] : s.Answers()) {
    study::ParticipantInfo p;
    p.participant = id;
    auto num = [&](const char* k) {
      return a.count(k) && !a.at(k).empty() ? std::atof(a.at(k).c_str()) : std::nan("");
    };
    p.gender = a.count("gender") ? a.at("gender") : "";
    p.age = num("age");
    for (int k = 0; k < 4; ++k) p.experience[k] = num(study::kExperienceColumns[k]);
    t.participants.push_back(p);
  }
  const std::string stimuli = s.StudyValue("stimuli");
  if (!stimuli.empty() && fs::exists(fs::path(stimuli) / "manifest.json"))
    t.metrics = study::ReadMetrics(fs::path(stimuli) / "manifest.json");
  return t;
}

int ExportStudy(const store::StudyStore& s, const fs::path& out) {
  fs::create_directories(out);
  int files = 0;
  const auto trials = s.Trials();  // superseded trials (replaced by a repeat) left out
  const auto all_trials = s.Trials(true);
  std::string csv = "participant,expression,block,trial,a_side,response,chose_a,rt_s\n";
  char b[512];
  auto q = [](const std::string& v) {
    return v.find(',') != std::string::npos ? "\"" + v + "\"" : v;
  };
  for (const auto& t : trials) {
    std::snprintf(b, sizeof b, "%s,%s,%d,%d,%s,%s,%d,%.4f\n", q(t.participant).c_str(),
                  q(t.expression).c_str(), t.block, t.trial, t.a_left ? "left" : "right",
                  t.response_left ? "left" : "right", t.chose_a, t.rt_s);
    csv += b;
  }
  WriteFileAtomically(out / "trials.csv", csv), ++files;
  std::string pc =
      "participant,gender,age,exp_games,exp_graphics,exp_facial_animation,exp_animated_movies\n";
  for (const auto& [id, a] : s.Answers()) {
    auto g = [&](const char* k) { return a.count(k) ? a.at(k) : std::string(); };
    pc += q(id) + "," + g("gender") + "," + g("age") + "," + g("exp_games") + "," +
          g("exp_graphics") + "," + g("exp_facial_animation") + "," + g("exp_animated_movies") +
          "\n";
  }
  WriteFileAtomically(out / "participants.csv", pc), ++files;
  // Per-subject preference scores.
  std::map<std::string, std::map<std::string, std::pair<int, int>>> score;
  std::vector<std::string> exprs;
  for (const auto& t : trials) {
    auto& c = score[t.participant][t.expression];
    c.first += t.chose_a, c.second += 1;
    if (std::find(exprs.begin(), exprs.end(), t.expression) == exprs.end())
      exprs.push_back(t.expression);
  }
  std::string ps = "participant";
  for (const auto& e : exprs) ps += "," + q(e);
  ps += "\n";
  for (const auto& [id, m] : score) {
    ps += q(id);
    for (const auto& e : exprs) {
      if (!m.count(e)) {
        ps += ",";
        continue;
      }
      std::snprintf(b, sizeof b, ",%.6g", static_cast<double>(m.at(e).first) / m.at(e).second);
      ps += b;
    }
    ps += "\n";
  }
  WriteFileAtomically(out / "preference_scores.csv", ps), ++files;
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
      {"frames_dropped",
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
    std::string tsv =
        "expression\tblock\ttrial\ta_side\tresponse\tchose_a\tresponse_time\tframes_dropped\t"
        "repeat_of\tsuperseded\n";
    for (const auto& t : all_trials) {
      if (t.participant != id) continue;
      std::snprintf(b, sizeof b, "%s\t%d\t%d\t%s\t%s\t%d\t%.4f\t%d\t%s\t%d\n", t.expression.c_str(),
                    t.block, t.trial, t.a_left ? "left" : "right",
                    t.response_left ? "left" : "right", t.chose_a, t.rt_s, t.frames_dropped,
                    t.repeat_of > 0 ? std::to_string(t.repeat_of).c_str() : "n/a",
                    t.superseded ? 1 : 0);
      tsv += b;
    }
    const std::string stem = "sub-" + id + "_task-" + task + "_beh";
    WriteFileAtomically(dir / (stem + ".tsv"), tsv), ++files;
    WriteFileAtomically(dir / (stem + ".json"), sidecar.dump(2) + "\n"), ++files;
  }
  return files;
}

}  // namespace facestudy::exporting
