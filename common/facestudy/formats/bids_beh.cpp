#include "facestudy/formats/bids_beh.h"

#include <cstdio>
#include <nlohmann/json.hpp>

#include "facestudy/common/atomic_output.h"
#include "facestudy/common/csv.h"
#include "facestudy/common/input_error.h"

namespace facestudy::formats {

namespace {

const std::vector<std::string> kColumns = {
    "expression",        "block",     "trial",     "a_side", "response", "chose_a", "response_time",
    "refreshes_dropped", "repeat_of", "superseded"};

nlohmann::json Sidecar(const std::string& task) {
  return {{"TaskName", task},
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
}

bool Side(const CsvTable& t, size_t row, const std::string& column) {
  const std::string& v = t.rows[row][static_cast<size_t>(t.Column(column))];
  if (v != "left" && v != "right")
    throw InputError(t.file, t.lines[row], column + " '" + v + "' is not left or right");
  return v == "left";
}

int Int(const CsvTable& t, size_t row, const std::string& column) {
  const std::string& v = t.rows[row][static_cast<size_t>(t.Column(column))];
  const double x = CsvNumber(v, t, row, column);
  if (x != std::floor(x))
    throw InputError(t.file, t.lines[row], column + " '" + v + "' is not a whole number");
  return static_cast<int>(x);
}

}  // namespace

std::string BehStem(const std::string& participant, const std::string& task) {
  return "sub-" + participant + "_task-" + task + "_beh";
}

int WriteBehFiles(const std::vector<BehRow>& rows, const std::string& participant,
                  const std::string& task, const std::filesystem::path& study_dir) {
  const std::filesystem::path dir = study_dir / ("sub-" + participant) / "beh";
  std::filesystem::create_directories(dir);
  std::vector<std::vector<std::string>> tsv{kColumns};
  for (const BehRow& t : rows) {
    char rt[32] = "n/a";
    if (std::isfinite(t.rt_s)) std::snprintf(rt, sizeof rt, "%.4f", t.rt_s);
    tsv.push_back({t.expression, std::to_string(t.block), std::to_string(t.trial),
                   t.a_left ? "left" : "right", t.response_left ? "left" : "right",
                   std::to_string(t.chose_a), rt, std::to_string(t.refreshes_dropped),
                   t.repeat_of > 0 ? std::to_string(t.repeat_of) : "n/a",
                   t.superseded ? "1" : "0"});
  }
  const std::string stem = BehStem(participant, task);
  WriteFileAtomically(dir / (stem + ".tsv"), FormatTsv(tsv));
  WriteFileAtomically(dir / (stem + ".json"), Sidecar(task).dump(2) + "\n");
  return 2;
}

std::vector<BehRow> ReadBehTsv(const std::filesystem::path& path) {
  const CsvTable t = ReadCsvTable(path);
  t.Require(kColumns);
  std::vector<BehRow> out;
  for (size_t i = 0; i < t.rows.size(); ++i) {
    const auto& r = t.rows[i];
    auto cell = [&](const char* c) -> const std::string& {
      return r[static_cast<size_t>(t.Column(c))];
    };
    BehRow b;
    b.expression = cell("expression");
    b.block = Int(t, i, "block"), b.trial = Int(t, i, "trial");
    b.a_left = Side(t, i, "a_side"), b.response_left = Side(t, i, "response");
    b.chose_a = Int(t, i, "chose_a");
    b.rt_s = cell("response_time") == "n/a"
                 ? std::nan("")
                 : CsvNumber(cell("response_time"), t, i, "response_time");
    b.refreshes_dropped = Int(t, i, "refreshes_dropped");
    b.repeat_of = cell("repeat_of") == "n/a" ? 0 : Int(t, i, "repeat_of");
    b.superseded = Int(t, i, "superseded") != 0;
    out.push_back(b);
  }
  return out;
}

}  // namespace facestudy::formats
