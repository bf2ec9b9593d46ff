#include "analysis/study/study_tables.h"

#include <algorithm>
#include <charconv>
#include <fstream>
#include <nlohmann/json.hpp>

#include "analysis/study/csv_table.h"
#include "facestudy/common/input_error.h"

namespace facestudy::study {

namespace {

std::string Lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
  return s;
}

double Number(const std::string& text, const CsvTable& t, size_t row, const std::string& column,
              bool allow_empty) {
  if (text.empty()) {
    if (allow_empty) return std::nan("");
    throw InputError(t.file, t.lines[row], column + " is empty");
  }
  double v = 0;
  const auto [p, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (ec != std::errc() || p != text.data() + text.size() || !std::isfinite(v))
    throw InputError(t.file, t.lines[row], column + " '" + text + "' is not a number");
  return v;
}

int Integer(const std::string& text, const CsvTable& t, size_t row, const std::string& column) {
  const double v = Number(text, t, row, column, false);
  if (v != std::floor(v))
    throw InputError(t.file, t.lines[row], column + " '" + text + "' is not an integer");
  return static_cast<int>(v);
}

bool Side(const std::string& text, const CsvTable& t, size_t row, const std::string& column) {
  const std::string s = Lower(text);
  if (s == "left") return true;
  if (s == "right") return false;
  throw InputError(t.file, t.lines[row], column + " '" + text + "' is not left or right");
}

}  // namespace

double MaleCode(const std::string& gender) {
  const std::string g = Lower(gender);
  if (g == "male" || g == "m") return 1.0;
  if (g == "female" || g == "f") return 0.0;
  return std::nan("");
}

std::vector<Trial> ReadTrials(const std::filesystem::path& path) {
  const CsvTable t = ReadCsvTable(path);
  t.Require(
      {"participant", "expression", "block", "trial", "a_side", "response", "chose_a", "rt_s"});
  const int cp = t.Column("participant"), ce = t.Column("expression"), cb = t.Column("block"),
            ct = t.Column("trial"), ca = t.Column("a_side"), cr = t.Column("response"),
            cc = t.Column("chose_a"), crt = t.Column("rt_s");
  std::vector<Trial> out;
  for (size_t i = 0; i < t.rows.size(); ++i) {
    const auto& r = t.rows[i];
    Trial tr;
    tr.participant = r[cp];
    tr.expression = r[ce];
    if (tr.participant.empty()) throw InputError(t.file, t.lines[i], "participant is empty");
    if (tr.expression.empty()) throw InputError(t.file, t.lines[i], "expression is empty");
    tr.block = Integer(r[cb], t, i, "block");
    tr.trial = Integer(r[ct], t, i, "trial");
    tr.a_left = Side(r[ca], t, i, "a_side");
    tr.response_left = Side(r[cr], t, i, "response");
    if (r[cc] != "0" && r[cc] != "1")
      throw InputError(t.file, t.lines[i], "chose_a '" + r[cc] + "' is not 0 or 1");
    tr.chose_a = r[cc] == "1";
    if (tr.chose_a != (tr.a_left == tr.response_left))
      throw InputError(
          t.file, t.lines[i],
          "chose_a " + r[cc] + " contradicts a_side " + r[ca] + " and response " + r[cr]);
    tr.rt_s = Number(r[crt], t, i, "rt_s", true);
    out.push_back(tr);
  }
  if (out.empty()) throw InputError(t.file, 2, "no trials");
  return out;
}

std::vector<ParticipantInfo> ReadParticipants(const std::filesystem::path& path) {
  const CsvTable t = ReadCsvTable(path);
  t.Require({"participant", "gender", "age", kExperienceColumns[0], kExperienceColumns[1],
             kExperienceColumns[2], kExperienceColumns[3]});
  std::vector<ParticipantInfo> out;
  for (size_t i = 0; i < t.rows.size(); ++i) {
    const auto& r = t.rows[i];
    ParticipantInfo p;
    p.participant = r[t.Column("participant")];
    p.gender = r[t.Column("gender")];
    p.age = Number(r[t.Column("age")], t, i, "age", true);
    for (int k = 0; k < 4; ++k)
      p.experience[k] =
          Number(r[t.Column(kExperienceColumns[k])], t, i, kExperienceColumns[k], true);
    out.push_back(p);
  }
  return out;
}

std::vector<ExpressionMetrics> ReadMetrics(const std::filesystem::path& path) {
  std::vector<ExpressionMetrics> out;
  if (path.extension() == ".json") {
    std::ifstream in(path);
    if (!in) throw InputError(path.string(), 0, "cannot be opened");
    nlohmann::json j;
    try {
      j = nlohmann::json::parse(in);
    } catch (const nlohmann::json::exception& e) {
      throw InputError(path.string(), 0, std::string("not valid JSON: ") + e.what());
    }
    if (!j.contains("expressions") || !j["expressions"].is_array())
      throw InputError(path.string(), 0, "has no \"expressions\" array (a stimulus manifest.json)");
    for (const auto& e : j["expressions"]) {
      ExpressionMetrics m;
      m.expression = e.value("name", "");
      auto num = [&](const char* key) {
        return e.contains(key) && e[key].is_number() ? e[key].get<double>() : std::nan("");
      };
      m.duration_s = num("duration_s"), m.head_speed_mm_s = num("head_speed_mm_s"),
      m.mesh_difference_mm = num("mesh_difference_mm");
      out.push_back(m);
    }
    return out;
  }
  const CsvTable t = ReadCsvTable(path);
  t.Require({"expression", "duration_s", "head_speed_mm_s", "mesh_difference_mm"});
  for (size_t i = 0; i < t.rows.size(); ++i) {
    const auto& r = t.rows[i];
    ExpressionMetrics m;
    m.expression = r[t.Column("expression")];
    m.duration_s = Number(r[t.Column("duration_s")], t, i, "duration_s", true);
    m.head_speed_mm_s = Number(r[t.Column("head_speed_mm_s")], t, i, "head_speed_mm_s", true);
    m.mesh_difference_mm =
        Number(r[t.Column("mesh_difference_mm")], t, i, "mesh_difference_mm", true);
    out.push_back(m);
  }
  return out;
}

std::optional<WeightCourses> ReadWeightCourses(const std::filesystem::path& manifest,
                                               const std::string& expression) {
  std::ifstream in(manifest);
  const nlohmann::json j = nlohmann::json::parse(in, nullptr, false);
  if (!j.is_object() || !j.contains("expressions")) return std::nullopt;
  const nlohmann::json* e = nullptr;
  for (const auto& x : j["expressions"])
    if (x.value("name", "") == expression) e = &x;
  if (!e || !e->contains("weights")) return std::nullopt;
  WeightCourses w;
  w.expression = expression;
  const auto dir = manifest.parent_path();
  for (const char* tech : {"A", "B"}) {
    const std::string rel = (*e)["weights"].value(tech, "");
    if (rel.empty() || !std::filesystem::exists(dir / rel)) return std::nullopt;
    const CsvTable t = ReadCsvTable(dir / rel);
    auto& labels = tech[0] == 'A' ? w.labels_a : w.labels_b;
    auto& cols = tech[0] == 'A' ? w.a : w.b;
    std::vector<int> idx;
    for (size_t c = 0; c < t.header.size(); ++c)
      if (t.header[c] != "frame" && t.header[c] != "time_s" && t.header[c] != "residual_mm")
        labels.push_back(t.header[c]), idx.push_back(static_cast<int>(c));
    cols.assign(idx.size(), {});
    const int ct = t.Column("time_s");
    for (size_t r = 0; r < t.rows.size(); ++r) {
      if (tech[0] == 'A') w.time_s.push_back(Number(t.rows[r][ct], t, r, "time_s", false));
      for (size_t k = 0; k < idx.size(); ++k)
        cols[k].push_back(Number(t.rows[r][idx[k]], t, r, t.header[idx[k]], false));
    }
  }
  return w;
}

}  // namespace facestudy::study
