#include "facestudy/formats/bids_beh.h"

#include <cstdio>
#include <nlohmann/json.hpp>

#include "facestudy/common/atomic_output.h"
#include "facestudy/common/csv.h"
#include "facestudy/common/input_error.h"
#include "facestudy/common/names.h"
#include "facestudy/formats/json_fields.h"

namespace facestudy::formats {

namespace {

using nlohmann::json;

// The columns every facestudy has written, then those of N-condition designs and browsers.
const std::vector<std::string> kColumns = {
    "expression",        "block",     "trial",     "a_side", "response", "chose_a", "response_time",
    "refreshes_dropped", "repeat_of", "superseded"};
const std::vector<std::string> kDesignColumns = {
    "condition_a", "condition_b", "left_condition", "right_condition", "chosen_condition",
    "design",      "reference",   "focus_lost",     "session"};

json Described(const std::string& description) {
  return {{"Description", description}};
}

json ConditionLevels(const BehDesign& d) {
  json levels = json::object();
  for (const std::string& c : d.conditions) levels[c] = "condition " + c + " of the stimulus set";
  return levels;
}

json Column(const std::string& description, const json& levels) {
  return {{"Description", description}, {"Levels", levels}};
}

// The first ten columns, as every facestudy has described them.
void DescribeTrialColumns(json& j) {
  j["expression"] = Described("the item (facial expression) whose two conditions were shown");
  j["block"] = Described("block number, from 1");
  j["trial"] = Described("trial number in presentation order, from 1");
  const json sides = {{"left", "left"}, {"right", "right"}};
  j["a_side"] =
      Column("screen side of the movie of condition_a (technique A in the paper)",
             {{"left", "condition_a on the left"}, {"right", "condition_a on the right"}});
  j["response"] = Column("key pressed: the side chosen as more natural", sides);
  j["chose_a"] = Column("1 if the movie of condition_a was chosen",
                        {{"0", "chose condition_b"}, {"1", "chose condition_a"}});
  j["response_time"] = {
      {"Description", "from the onset of the first frame of the trial to the key press"},
      {"Units", "s"}};
  j["refreshes_dropped"] =
      Described("display refreshes that missed their deadline during the trial");
  j["repeat_of"] = Described(
      "n/a, or the trial number this trial repeats (a trial with dropped frames is shown "
      "again at the end of its block when the protocol says so)");
  j["superseded"] = Column("1 if a later repeat replaces this trial; trials.csv leaves it out",
                           {{"0", "valid"}, {"1", "replaced by its repeat"}});
}

void DescribeDesignColumns(json& j, const BehDesign& d) {
  const json conditions = ConditionLevels(d);
  j["condition_a"] =
      Column("the pair's first condition (a_side and chose_a refer to it)", conditions);
  j["condition_b"] = Column("the pair's second condition", conditions);
  j["left_condition"] = Column("the condition shown on the left", conditions);
  j["right_condition"] = Column("the condition shown on the right", conditions);
  j["chosen_condition"] = Column("the condition chosen as more natural", conditions);
  j["design"] = Column("the design's kind (the sidecar's Design gives the whole design)",
                       {{d.kind, d.kind == "pairs" ? "two conditions of one item side by side, "
                                                     "one chosen (2AFC)"
                                                   : "the design of kind " + d.kind}});
  j["reference"] = Column(
      "the condition the design compares every other one against; n/a "
      "when it compares every pair or a list",
      conditions);
  j["focus_lost"] = Described(
      "times the browser page lost focus or visibility during the trial; n/a outside a "
      "browser");
  j["session"] = Described(
      "the sitting (facestudy session) that answered the trial, from 1; the sidecar's "
      "Sessions describes each, with its display and browser");
  if (d.questions.size() > 1) {
    json levels = json::object();
    for (const auto& [id, prompt] : d.questions) levels[id] = prompt;
    j["question"] = {{"Description",
                      "the question the row answers: a trial is one row per question, asked in "
                      "the order of Design's questions"},
                     {"Levels", levels}};
  }
}

json SessionJson(const BehSession& s) {
  json j = {{"session", s.session},
            {"machine", s.machine},
            {"driver", s.driver},
            {"timing_mode", s.timing_mode},
            {"timing_policy", s.timing_policy},
            {"timestamp_source", s.timestamp_source},
            {"scheduling", s.scheduling},
            {"back_buffer", s.back_buffer},
            {"program_version", s.program_version},
            {"measured_refresh_hz", s.measured_refresh_hz},
            {"pair_width_deg", s.pair_width_deg}};
  for (const auto& [key, text] :
       {std::pair<const char*, const std::string*>{"client", &s.client}, {"audio", &s.audio}}) {
    if (text->empty()) continue;
    json value = json::parse(*text, nullptr, /*allow_exceptions=*/false);
    j[key] = value.is_object() ? value : json(*text);
  }
  return j;
}

// The catch column and the catch clips as levels of the condition columns, for a file
// that holds catch trials.
void DescribeCatchColumn(json& j) {
  j["catch"] = Column(
      "n/a, or the kind of catch trial: one with a known right answer, the clip of "
      "condition_a, left out of the analysis (trials.csv marks it in catch_correct)",
      {{"frozen", "a clip against the same clip frozen on its first frame"},
       {"identical", "a candidate identical to the reference clip"},
       {"offset", "a clip against the same clip with its pictures 400 ms behind its sound"},
       {"n/a", "a trial of the design"}});
  const json levels = {{"frozen", "catch trial: the other clip frozen on its first frame"},
                       {"identical", "catch trial: the reference clip itself as a candidate"},
                       {"offset", "catch trial: the other clip 400 ms out of sync with its sound"}};
  for (const char* c :
       {"condition_a", "condition_b", "left_condition", "right_condition", "chosen_condition"})
    if (j[c].contains("Levels"))
      for (const auto& [k, v] : levels.items()) j[c]["Levels"][k] = v;
}

bool HasCatchTrials(const BehFiles& f) {
  for (const BehRow& r : f.rows)
    if (!r.catch_kind.empty()) return true;
  return false;
}

bool HasSound(const BehFiles& f) {
  for (const BehRow& r : f.rows)
    if (std::isfinite(r.audio_offset_ms)) return true;
  return false;
}

void DescribeSoundColumn(json& j) {
  j["audio_offset_ms"] = {
      {"Description",
       "the trial's sound: its first sample at the audio output minus the presentation of "
       "the first video frame (frame 0), as the runner measured it (the lab window: "
       "PortAudio's output time against the predicted flip; a browser: the Web Audio "
       "output clock against the frame clock); positive: the sound came late; n/a: the "
       "trial played no sound. A photodiode and a microphone measure the true offset"},
      {"Units", "ms"}};
}

bool HasRatings(const BehFiles& f) {
  for (const BehRow& r : f.rows)
    if (std::isfinite(r.rating)) return true;
  return false;
}

json Sidecar(const BehFiles& f) {
  json j = {{"TaskName", f.task}};
  DescribeTrialColumns(j);
  DescribeDesignColumns(j, f.design);
  if (HasCatchTrials(f)) DescribeCatchColumn(j);
  if (HasSound(f)) DescribeSoundColumn(j);
  if (HasRatings(f))
    j["rating"] = {{"Description",
                    "the rating of the row's clip (condition_a) on the question's scale (the "
                    "sidecar's Design names the questions; response and chose_a are n/a)"}};
  j["Design"] = json::parse(DesignJson(f.design));
  j["Sessions"] = json::array();
  for (const BehSession& s : f.sessions) j["Sessions"].push_back(SessionJson(s));
  return j;
}

std::vector<std::string> RowCells(const BehRow& t) {
  char rt[32] = "n/a";
  if (std::isfinite(t.rt_s)) std::snprintf(rt, sizeof rt, "%.4f", t.rt_s);
  auto na = [](int v, int none) { return v == none ? std::string("n/a") : std::to_string(v); };
  return {t.expression,
          std::to_string(t.block),
          std::to_string(t.trial),
          t.a_left ? "left" : "right",
          t.response_left ? "left" : "right",
          std::to_string(t.chose_a),
          rt,
          std::to_string(t.refreshes_dropped),
          t.repeat_of > 0 ? std::to_string(t.repeat_of) : "n/a",
          t.superseded ? "1" : "0",
          t.condition_a,
          t.condition_b,
          t.a_left ? t.condition_a : t.condition_b,
          t.a_left ? t.condition_b : t.condition_a,
          t.chose_a ? t.condition_a : t.condition_b,
          t.design,
          t.reference.empty() ? "n/a" : t.reference,
          na(t.focus_lost, -1),
          na(t.session, 0)};
}

// "%.6g" of a finite value, "n/a" otherwise.
std::string NumberOrNa(double v) {
  if (!std::isfinite(v)) return "n/a";
  char b[32];
  std::snprintf(b, sizeof b, "%.6g", v);
  return b;
}

const std::string& Cell(const CsvTable& t, size_t row, const std::string& column) {
  return t.rows[row][static_cast<size_t>(t.Column(column))];
}

bool Side(const CsvTable& t, size_t row, const std::string& column) {
  const std::string& v = Cell(t, row, column);
  if (v != "left" && v != "right")
    throw InputError(t.file, t.lines[row], column + " '" + v + "' is not left or right");
  return v == "left";
}

int Int(const CsvTable& t, size_t row, const std::string& column) {
  const std::string& v = Cell(t, row, column);
  const double x = CsvNumber(v, t, row, column);
  if (x != std::floor(x) || std::fabs(x) > 1e9)
    throw InputError(t.file, t.lines[row], column + " '" + v + "' is not a whole number");
  return static_cast<int>(x);
}

// An optional whole-number column: `none` when absent or n/a.
int OptionalInt(const CsvTable& t, size_t row, const std::string& column, int none) {
  if (t.Column(column) < 0 || Cell(t, row, column) == "n/a") return none;
  const int v = Int(t, row, column);
  if (v < 0) throw InputError(t.file, t.lines[row], column + " " + std::to_string(v) + " < 0");
  return v;
}

// The pair's conditions (both or neither), checked against the shown and chosen ones.
void ReadConditions(const CsvTable& t, size_t i, BehRow& b) {
  const bool has_a = t.Column("condition_a") >= 0, has_b = t.Column("condition_b") >= 0;
  if (has_a != has_b)
    throw InputError(t.file, 1, "condition_a and condition_b go together: give both or neither");
  if (!has_a) return;
  b.condition_a = Cell(t, i, "condition_a"), b.condition_b = Cell(t, i, "condition_b");
  CheckLabel(b.condition_a, "condition_a", t.file, t.lines[i]);
  CheckLabel(b.condition_b, "condition_b", t.file, t.lines[i]);
  if (b.condition_a == b.condition_b)
    throw InputError(t.file, t.lines[i], "the pair compares '" + b.condition_a + "' with itself");
  // left_condition, right_condition and chosen_condition, as the writer makes them.
  const std::vector<std::string> expected = RowCells(b);
  for (size_t c = kColumns.size() + 2; c < kColumns.size() + 5; ++c) {
    const std::string& column = kDesignColumns[c - kColumns.size()];
    if (t.Column(column) >= 0 && Cell(t, i, column) != expected[c])
      throw InputError(t.file, t.lines[i],
                       column + " '" + Cell(t, i, column) + "' contradicts a_side, chose_a and " +
                           "the pair (" + b.condition_a + " against " + b.condition_b + ")");
  }
}

BehRow ReadRow(const CsvTable& t, size_t i) {
  BehRow b;
  b.expression = Cell(t, i, "expression");
  b.block = Int(t, i, "block"), b.trial = Int(t, i, "trial");
  b.a_left = Side(t, i, "a_side"), b.response_left = Side(t, i, "response");
  b.chose_a = Int(t, i, "chose_a");
  if (b.chose_a != 0 && b.chose_a != 1)
    throw InputError(t.file, t.lines[i], "chose_a " + std::to_string(b.chose_a) + " is not 0 or 1");
  const std::string& rt = Cell(t, i, "response_time");
  b.rt_s = rt == "n/a" ? std::nan("") : CsvNumber(rt, t, i, "response_time");
  b.refreshes_dropped = Int(t, i, "refreshes_dropped");
  b.repeat_of = Cell(t, i, "repeat_of") == "n/a" ? 0 : Int(t, i, "repeat_of");
  b.superseded = Int(t, i, "superseded") != 0;
  ReadConditions(t, i, b);
  if (t.Column("design") >= 0) b.design = Cell(t, i, "design");
  if (b.design != "pairs" && b.design != "xab")
    throw InputError(t.file, t.lines[i], "design '" + b.design + "' is not pairs or xab");
  if (t.Column("reference") >= 0 && Cell(t, i, "reference") != "n/a")
    b.reference = Cell(t, i, "reference");
  b.focus_lost = OptionalInt(t, i, "focus_lost", -1);
  b.session = OptionalInt(t, i, "session", 0);
  if (t.Column("question") >= 0 && Cell(t, i, "question") != "n/a")
    b.question = Cell(t, i, "question");
  if (t.Column("catch") >= 0 && Cell(t, i, "catch") != "n/a") {
    b.catch_kind = Cell(t, i, "catch");
    if (b.catch_kind != "frozen" && b.catch_kind != "identical" && b.catch_kind != "offset")
      throw InputError(t.file, t.lines[i],
                       "catch '" + b.catch_kind + "' is not frozen, identical, offset or n/a");
  }
  if (t.Column("audio_offset_ms") >= 0 && Cell(t, i, "audio_offset_ms") != "n/a")
    b.audio_offset_ms = CsvNumber(Cell(t, i, "audio_offset_ms"), t, i, "audio_offset_ms");
  return b;
}

}  // namespace

std::string BehStem(const std::string& participant, const std::string& task) {
  return "sub-" + participant + "_task-" + task + "_beh";
}

std::string DesignJson(const BehDesign& d) {
  json j = {{"kind", d.kind}, {"pairs", d.pairs}, {"conditions", d.conditions}};
  if (!d.reference.empty()) j["reference"] = d.reference;
  j["condition_pairs"] = json::array();
  for (const auto& [a, b] : d.condition_pairs) j["condition_pairs"].push_back({a, b});
  if (d.questions.size() > 1) {
    j["questions"] = json::array();
    for (const auto& [id, prompt] : d.questions)
      j["questions"].push_back({{"id", id}, {"prompt", prompt}});
  }
  return j.dump();
}

BehDesign ParseDesignJson(const std::string& text, const std::string& source) {
  const json j = json::parse(text, nullptr, /*allow_exceptions=*/false);
  if (j.is_discarded()) throw InputError(source, 0, "the recorded design is not valid JSON");
  const JsonField f(j, source, "design");
  BehDesign d;
  d.kind = f.At("kind").String();
  d.pairs = f.At("pairs").String();
  d.reference = f.String("reference", "");
  d.conditions = f.At("conditions").Strings();
  d.condition_pairs.clear();
  for (const JsonField& p : f.At("condition_pairs").Items()) {
    const std::vector<std::string> two = p.Strings();
    if (two.size() != 2) p.Fail("is not a pair of two conditions");
    d.condition_pairs.emplace_back(two[0], two[1]);
  }
  if (j.contains("questions"))
    for (const JsonField& q : f.At("questions").Items())
      d.questions.emplace_back(q.At("id").String(), q.At("prompt").String());
  return d;
}

int WriteBehFiles(const BehFiles& f, const std::filesystem::path& study_dir) {
  const std::filesystem::path dir = study_dir / ("sub-" + f.participant) / "beh";
  std::filesystem::create_directories(dir);
  std::vector<std::vector<std::string>> tsv{kColumns};
  tsv[0].insert(tsv[0].end(), kDesignColumns.begin(), kDesignColumns.end());
  const bool questions = f.design.questions.size() > 1;
  if (questions) tsv[0].push_back("question");
  const bool catches = HasCatchTrials(f);  // a file without them keeps its bytes
  if (catches) tsv[0].push_back("catch");
  const bool sound = HasSound(f);  // a silent file keeps its bytes
  if (sound) tsv[0].push_back("audio_offset_ms");
  const bool ratings = HasRatings(f);
  if (ratings) tsv[0].push_back("rating");
  for (const BehRow& t : f.rows) {
    tsv.push_back(RowCells(t));
    if (std::isfinite(t.rating))
      tsv.back()[4] = tsv.back()[5] = tsv.back()[14] = "n/a";  // no choice
    if (questions) tsv.back().push_back(t.question.empty() ? "n/a" : t.question);
    if (catches) tsv.back().push_back(t.catch_kind.empty() ? "n/a" : t.catch_kind);
    if (sound) tsv.back().push_back(NumberOrNa(t.audio_offset_ms));
    if (ratings) tsv.back().push_back(NumberOrNa(t.rating));
  }
  const std::string stem = BehStem(f.participant, f.task);
  WriteFileAtomically(dir / (stem + ".tsv"), FormatTsv(tsv));
  WriteFileAtomically(dir / (stem + ".json"), Sidecar(f).dump(2) + "\n");
  return 2;
}

std::vector<BehRow> ReadBehTsv(const std::filesystem::path& path) {
  const CsvTable t = ReadCsvTable(path);
  t.Require(kColumns);
  std::vector<BehRow> out;
  for (size_t i = 0; i < t.rows.size(); ++i) out.push_back(ReadRow(t, i));
  return out;
}

}  // namespace facestudy::formats
