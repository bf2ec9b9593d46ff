#include "runner/export/study_export.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <map>
#include <set>

#include "facestudy/common/atomic_output.h"
#include "facestudy/common/csv.h"
#include "facestudy/common/input_error.h"
#include "facestudy/common/names.h"
#include "facestudy/common/version.h"
#include "facestudy/formats/bids_beh.h"
#include "facestudy/formats/bids_dataset.h"
#include "facestudy/formats/study_tables.h"
#include "runner/store/record_study.h"
#include "runner/store/study_folder.h"

namespace facestudy::exporting {

namespace fs = std::filesystem;

namespace {

// The design of a study recorded before designs were kept: its trials' condition pairs.
formats::BehDesign DesignOfTrials(const std::vector<store::TrialRecord>& trials) {
  formats::BehDesign d;
  d.conditions.clear(), d.condition_pairs.clear();
  std::set<std::pair<std::string, std::string>> unordered;
  for (const auto& t : trials) {
    if (!t.catch_kind.empty()) continue;  // a catch trial's clips are no condition pair
    for (const std::string& c : {t.condition_a, t.condition_b})
      if (std::find(d.conditions.begin(), d.conditions.end(), c) == d.conditions.end())
        d.conditions.push_back(c);
    const std::pair<std::string, std::string> pair{t.condition_a, t.condition_b};
    if (std::find(d.condition_pairs.begin(), d.condition_pairs.end(), pair) ==
        d.condition_pairs.end())
      d.condition_pairs.push_back(pair);
    unordered.insert(std::minmax(t.condition_a, t.condition_b));
  }
  if (trials.empty()) return formats::BehDesign{};
  const size_t n = d.conditions.size();
  d.pairs = unordered.size() == n * (n - 1) / 2 ? "all" : "list";
  return d;
}

// The sessions of one participant, numbered from 1; `numbers` maps store ids to them.
std::vector<formats::BehSession> SessionsOf(const std::vector<store::StoredSession>& all,
                                            const std::string& participant,
                                            std::map<long long, int>& numbers) {
  std::vector<formats::BehSession> out;
  for (const store::StoredSession& s : all) {
    if (s.participant != participant) continue;
    const store::SessionInfo& i = s.info;
    formats::BehSession b;
    b.session = static_cast<int>(out.size()) + 1;
    b.machine = i.machine, b.driver = i.driver, b.timing_mode = i.timing_mode;
    b.timing_policy = i.timing_policy, b.timestamp_source = i.timestamp_source;
    b.scheduling = i.scheduling, b.back_buffer = i.back_buffer;
    b.program_version = i.program_version;
    b.measured_refresh_hz = i.measured_refresh_hz, b.pair_width_deg = i.pair_width_deg;
    b.client = i.client, b.audio = i.audio;
    numbers[s.id] = b.session;
    out.push_back(b);
  }
  return out;
}

// The derived tables (trials.csv, participants.csv, preference_scores.csv), which BIDS
// keeps under derivatives/<pipeline>/.
int WriteDerivedTables(const study::StudyTables& tables, const std::string& name,
                       const fs::path& dir) {
  formats::WriteDatasetDescription(
      {name, "derivative", kVersion,
       "trials.csv (the valid trials), participants.csv and preference_scores.csv "
       "(participant x expression: the fraction choosing condition_a)"},
      dir);
  formats::WriteTrials(tables.trials, dir / "trials.csv");
  std::vector<std::string> declared;
  for (const auto& item : tables.plan.questionnaire) declared.push_back(item.id);
  formats::WriteParticipants(tables.participants,
                             formats::ParticipantColumns(tables.participants, declared),
                             dir / "participants.csv");
  // Per-subject preference scores: participants sorted, expressions in order of appearance;
  // of the design's trials (a catch trial's answer is no preference), and of the first
  // question's answers where a trial asks several.
  const std::string first =
      tables.plan.questions.empty() ? "" : tables.plan.questions.front().first;
  std::vector<study::Trial> preferences;
  for (const auto& t : tables.trials)
    if (t.catch_correct < 0 && (t.question.empty() || t.question == first))
      preferences.push_back(t);
  std::vector<std::string> ids, exprs;
  for (const auto& t : preferences) {
    if (std::find(ids.begin(), ids.end(), t.participant) == ids.end()) ids.push_back(t.participant);
    if (std::find(exprs.begin(), exprs.end(), t.expression) == exprs.end())
      exprs.push_back(t.expression);
  }
  std::sort(ids.begin(), ids.end());
  formats::WritePreferenceScores(formats::ScorePreferences(preferences, ids, exprs),
                                 dir / "preference_scores.csv");
  return 4;
}

// An item's participants.json entry: its prompt as Description; Levels, each answer it
// takes with its meaning (a choice's option; a scale's point with the point's label, or
// the point where it has none); Units, a number's unit.
formats::ParticipantsColumn ParticipantsColumnOf(const protocol::QuestionnaireItem& item) {
  formats::ParticipantsColumn c{item.id, item.prompt};
  const std::vector<std::string> values = item.choices();
  for (size_t i = 0; i < values.size(); ++i) {
    const std::string label = item.ChoiceLabel(i);
    c.levels.emplace_back(values[i], label.empty() ? values[i] : label);
  }
  if (item.type == "number") c.units = item.unit;
  return c;
}

// participants.tsv: one column per questionnaire item (the protocol's, in its order, or
// the answers' for a study recorded before the questionnaire was kept).
int WriteParticipantsTable(const store::StudyStore& s, const fs::path& out) {
  const auto answers = s.Answers();
  std::vector<protocol::QuestionnaireItem> items = store::RecordedQuestionnaire(s);
  std::set<std::string> ids;
  for (const auto& item : items) ids.insert(item.id);
  for (const auto& [participant, a] : answers)
    for (const auto& [id, value] : a)
      if (ids.insert(id).second)
        items.push_back({id, "questionnaire answer '" + id + "'", "unknown", {}});
  formats::ParticipantsTable t;
  for (const auto& item : items) {
    if (item.id == "participant_id" || item.id.find_first_of("\t\r\n") != std::string::npos)
      throw InputError(
          s.path(), 0,
          "questionnaire item '" + Printable(item.id) + "' cannot name a participants.tsv column");
    t.columns.push_back(ParticipantsColumnOf(item));
  }
  for (const std::string& id : s.Participants()) {
    t.participants.push_back(id);
    t.values.emplace_back();
    const auto it = answers.find(id);
    for (const auto& item : items) {
      const std::string v = it == answers.end() || !it->second.count(item.id)
                                ? std::string()
                                : it->second.at(item.id);
      if (v.find_first_of("\t\r\n") != std::string::npos)
        throw InputError(
            s.path(), 0,
            "participant " + id + "'s answer to '" + item.id + "' holds a tab or a line break");
      t.values.back().push_back(v);
    }
  }
  return formats::WriteParticipantsTsv(t, out);
}

// The BIDS behavioural files of every participant, every trial shown (bids_beh.h).
int WriteBehaviouralFiles(const store::StudyStore& s, const std::string& task,
                          const formats::BehDesign& design, const fs::path& out) {
  const auto all_trials = s.Trials(true);
  const std::string reference = design.pairs == "reference" ? design.reference : "";
  const auto sessions = s.Sessions();
  int files = 0;
  for (const auto& id : s.Participants()) {
    formats::BehFiles f{id, task, design, {}, {}};
    std::map<long long, int> numbers;
    f.sessions = SessionsOf(sessions, id, numbers);
    const bool questions = design.questions.size() > 1;
    for (const auto& t : all_trials) {
      if (t.participant != id) continue;
      formats::BehRow row{t.expression,    t.block,
                          t.trial,         t.a_left,
                          t.response_left, t.chose_a,
                          t.rt_s,          t.refreshes_dropped,
                          t.repeat_of,     t.superseded,
                          t.condition_a,   t.condition_b,
                          design.kind,     reference,
                          t.focus_lost,    numbers.count(t.session) ? numbers.at(t.session) : 0};
      if (questions) row.question = design.questions.front().first;
      row.catch_kind = t.catch_kind, row.audio_offset_ms = t.timing.audio_offset_ms;
      for (const store::RatingRecord& r : t.ratings) {  // a rating trial: a row per question
        if (questions) row.question = r.question;
        row.rating = r.value, row.rt_s = r.submit_s;
        if (r.position > 0) row.condition_a = r.condition;  // a MUSHRA trial: a row per clip too
        f.rows.push_back(row);
      }
      if (!t.ratings.empty()) continue;
      f.rows.push_back(row);
      for (const store::QuestionResponse& q : t.further) {  // one row per further question
        row.question = q.question, row.response_left = q.response_left;
        row.chose_a = q.chose_a, row.rt_s = q.rt_s;
        f.rows.push_back(row);
      }
    }
    files += formats::WriteBehFiles(f, out);
  }
  return files;
}

std::string Readme(const std::string& name, const formats::BehDesign& d) {
  std::string conditions;
  for (const std::string& c : d.conditions) conditions += (conditions.empty() ? "" : ", ") + c;
  return "# " + name +
         "\n\n"
         "A two-alternative forced-choice (2AFC) preference study of facial animation, "
         "exported by facestudy " +
         kVersion +
         ". Each trial showed one item (an expression) in two conditions side by side; the "
         "participant chose the more natural one.\n\n"
         "Conditions: " +
         conditions + " (design: " + d.kind + ", pairs: " + d.pairs +
         (d.reference.empty() ? "" : ", reference: " + d.reference) +
         ").\n\n"
         "- `participants.tsv`: each participant's questionnaire answers.\n"
         "- `sub-<id>/beh/sub-<id>_task-" +
         name +
         "_beh.tsv`: every trial shown, repeats and the trials they replace included; the "
         "JSON sidecar describes each column, the design and each session's display and "
         "browser.\n"
         "- `derivatives/facestudy/`: `trials.csv` (the valid trials), `participants.csv` and "
         "`preference_scores.csv`, which `facestudy analyze --trials` reads.\n";
}

}  // namespace

study::StudyTables StudyTablesFrom(const store::StudyStore& s) {
  study::StudyTables t;
  const std::optional<formats::BehDesign> design = store::RecordedDesign(s);
  const std::string first =
      design && design->questions.size() > 1 ? design->questions.front().first : "";
  for (const auto& r : s.Trials()) {
    if (!r.ratings.empty()) continue;  // a rating is no choice: ratings.csv holds them
    // Dropped refreshes are known where refreshes were counted (not for simulated trials).
    t.trials.push_back({r.participant, r.expression, r.block, r.trial, r.a_left, r.response_left,
                        r.chose_a, r.rt_s, r.condition_a, r.condition_b, r.focus_lost,
                        r.refreshes_shown > 0 ? r.refreshes_dropped : -1});
    t.trials.back().question = first;
    t.trials.back().audio_offset_ms = r.timing.audio_offset_ms;  // NaN: no sound
    // A catch trial's right answer is its first condition: chose_a says it was answered right.
    const bool catch_trial = !r.catch_kind.empty();
    t.trials.back().catch_correct = catch_trial ? r.chose_a : -1;
    for (const store::QuestionResponse& q : r.further) {  // a trial per further question
      CheckId(q.question, "question id", s.path());       // it names files of the report
      study::Trial further = t.trials.back();
      further.question = q.question, further.response_left = q.response_left;
      further.chose_a = q.chose_a, further.rt_s = q.rt_s;
      further.catch_correct = catch_trial ? q.chose_a : -1;
      t.trials.push_back(further);
    }
  }
  t.plan = store::RecordedAnalysisPlan(s);
  std::vector<std::string> declared;
  for (const auto& item : t.plan.questionnaire) declared.push_back(item.id);
  for (const auto& [id, answers] : s.Answers()) {
    study::ParticipantInfo p;
    p.participant = id;
    for (const std::string& c : declared)  // the protocol's order, then any other answer
      p.answers.push_back({c, answers.count(c) ? answers.at(c) : ""});
    for (const auto& [c, v] : answers)
      if (std::find(declared.begin(), declared.end(), c) == declared.end())
        p.answers.push_back({c, v});
    t.participants.push_back(p);
  }
  const std::string stimuli = s.StudyValue("stimuli");
  if (!stimuli.empty() && fs::exists(fs::path(stimuli) / "manifest.json"))
    t.metrics = formats::ReadMetrics(fs::path(stimuli) / "manifest.json");
  return t;
}

namespace {

// A rating design's answers as derivatives/facestudy/ratings.csv, the table `analyze
// --ratings` reads (participant, item, condition, question, rating, then first_move_s,
// submit_s, plays, watched, block, trial, position: a MUSHRA clip's place in the order
// shown, empty for a one-clip trial), the valid trials in presentation order; 0 files
// for a study without ratings.
int WriteRatingsTable(const store::StudyStore& s, const fs::path& dir) {
  std::vector<std::vector<std::string>> rows{{"participant", "item", "condition", "question",
                                              "rating", "first_move_s", "submit_s", "plays",
                                              "watched", "block", "trial", "position"}};
  auto num = [](double v) { return std::isfinite(v) ? formats::FormatNumber(v) : std::string(); };
  for (const store::TrialRecord& t : s.Trials())
    for (const store::RatingRecord& r : t.ratings) {  // a MUSHRA clip's: its own
      const bool clip = r.position > 0;
      rows.push_back({t.participant, t.expression, clip ? r.condition : t.condition_a, r.question,
                      num(r.value), num(r.first_move_s), num(r.submit_s),
                      std::to_string(clip ? r.plays : t.plays), num(clip ? r.watched : t.watched),
                      std::to_string(t.block), std::to_string(t.trial),
                      clip ? std::to_string(r.position) : std::string()});
    }
  if (rows.size() == 1) return 0;
  WriteFileAtomically(dir / "ratings.csv", FormatCsv(rows));
  return 1;
}

}  // namespace

int ExportStudy(const store::StudyStore& s, const fs::path& out) {
  fs::create_directories(out);
  // The ids name files: a database written by another program, or edited, must not choose
  // a path (sub-../../x).
  const std::string db = s.path();
  for (const auto& id : s.Participants()) CheckId(id, "participant id", db);
  if (!s.StudyValue("name").empty()) CheckId(s.StudyValue("name"), "study name", db);
  const std::string task = s.StudyValue("name").empty() ? "preference" : s.StudyValue("name");
  const formats::BehDesign design =
      store::RecordedDesign(s).value_or(DesignOfTrials(s.Trials(true)));
  formats::WriteDatasetDescription({task, "raw", kVersion, "the export of a facestudy study"}, out);
  WriteFileAtomically(out / "README", Readme(task, design));
  int files = 2 + WriteParticipantsTable(s, out);
  files += WriteBehaviouralFiles(s, task, design, out);
  // superseded trials left out
  files += WriteDerivedTables(StudyTablesFrom(s), task, out / kDerivativesFolder);
  files += WriteRatingsTable(s, out / kDerivativesFolder);
  return files;
}

std::string ExportSummary::BriefReport() const {
  return "wrote " + std::to_string(files) + " files to " + out.string();
}

ExportSummary ExportStudyFolder(const fs::path& study_dir, const fs::path& out_dir) {
  const auto study = store::OpenStudyForReading(study_dir);
  AtomicFolder folder(out_dir, "dataset_description.json");  // whole, or not at all
  ExportSummary s;
  s.files = ExportStudy(*study, folder.staging());
  s.out = out_dir;
  folder.Commit();
  return s;
}

}  // namespace facestudy::exporting
