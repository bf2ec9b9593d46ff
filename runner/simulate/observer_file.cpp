#include "runner/simulate/observer_file.h"

#include <cmath>
#include <cstdio>
#include <sstream>
#include <utility>
#include <vector>

#include "facestudy/common/atomic_output.h"
#include "facestudy/common/input_error.h"
#include "facestudy/common/number_text.h"
#include "runner/protocol/toml_fields.h"
#include "runner/simulate/rater_file.h"

namespace facestudy::simulate {

namespace {

using protocol::fields::Line;

struct Field {
  const char* key;
  double ObserverModel::*value;
  double low, high;  // the allowed range, inclusive
};

struct Section {
  const char* name;
  std::vector<Field> fields;
};

const std::vector<Section>& Sections() {
  constexpr double kInf = INFINITY;
  static const std::vector<Section> kSections = {
      {"preference",
       {{"intercept", &ObserverModel::intercept, -kInf, kInf},
        {"speed_slope", &ObserverModel::speed_slope, -kInf, kInf},
        {"duration_slope", &ObserverModel::duration_slope, -kInf, kInf},
        {"mesh_slope", &ObserverModel::mesh_slope, -kInf, kInf},
        {"movies_slope", &ObserverModel::movies_slope, -kInf, kInf},
        {"bias_sd", &ObserverModel::bias_sd, 0, kInf},
        {"lapse", &ObserverModel::lapse, 0, 1}}},
      {"side", {{"side_sd", &ObserverModel::side_sd, 0, kInf}}},
      {"questionnaire",
       {{"games_gap", &ObserverModel::games_gap, -4, 4},
        {"graphics_gap", &ObserverModel::graphics_gap, -4, 4}}},
      {"reaction_time",
       {{"mu", &ObserverModel::rt_mu, -kInf, kInf},
        {"sigma", &ObserverModel::rt_sigma, 0, kInf},
        {"tau", &ObserverModel::rt_tau, 0, kInf}}},
  };
  return kSections;
}

double Number(const toml::node& n, const std::string& file, const std::string& key) {
  return protocol::fields::FiniteNumber(n, file, key);
}

void ReadSection(const toml::table& t, const Section& s, const std::string& file,
                 ObserverModel& m) {
  for (auto&& [k, v] : t) {
    const std::string key(k.str());
    const Field* f = nullptr;
    for (const Field& field : s.fields)
      if (key == field.key) f = &field;
    if (!f) throw InputError(file, Line(v), "unknown key '" + key + "' in [" + s.name + "]");
    const double x = Number(v, file, key);
    if (x < f->low || x > f->high)
      throw InputError(file, Line(v), "'" + key + "' = " + std::to_string(x) + " is out of range");
    m.*(f->value) = x;
  }
}

// One [answers.ITEM] table `t`: answer weights, or a number's mean and sd.
AnswerDistribution ReadDistribution(const toml::table& t, const std::string& item,
                                    const std::string& file) {
  const std::string where = "[answers." + item + "]";
  AnswerDistribution d;
  bool mean = false, sd = false;
  for (auto&& [k, v] : t) {
    const std::string key(k.str());
    const double x = Number(v, file, key);
    if (key == "mean" || key == "sd") {
      if (!d.weights.empty())
        throw InputError(file, Line(v),
                         where + " mixes '" + key +
                             "' with answer weights: give a number item a mean and sd, a "
                             "choice or scale item a weight per answer");
      if (key == "sd" && x < 0)
        throw InputError(file, Line(v),
                         where + " sd = " + ReportNumber("%g", x) + " must be 0 or more");
      if (key == "mean") d.mean = x, mean = true;
      if (key == "sd") d.sd = x, sd = true;
      continue;
    }
    if (mean || sd)
      throw InputError(file, Line(v),
                       where + " mixes the answer weight '" + key +
                           "' with a mean and sd: give a number item a mean and sd, a choice "
                           "or scale item a weight per answer");
    if (x < 0)
      throw InputError(file, Line(v),
                       where + " the weight of answer '" + key + "' is " + ReportNumber("%g", x) +
                           ": a relative weight must be 0 or more");
    d.weights[key] = x;
  }
  if (mean != sd)
    throw InputError(file, Line(t), where + " needs both a mean and an sd (a number item)");
  double total = 0;
  for (const auto& [answer, w] : d.weights) total += w;
  if (!mean && total <= 0)
    throw InputError(file, Line(t),
                     where +
                         " gives no answer a weight above 0 (relative weights per answer, "
                         "or a mean and sd for a number item)");
  return d;
}

// The [answers] table `t`: a table per questionnaire item.
void ReadAnswers(const toml::table& t, const std::string& file, ObserverModel& m) {
  for (auto&& [k, v] : t) {
    const std::string item(k.str());
    const toml::table* d = v.as_table();
    if (!d)
      throw InputError(file, Line(v),
                       "'answers." + item + "' must be a table ([answers." + item +
                           "] with a weight per answer, or a mean and sd)");
    m.answers[item] = ReadDistribution(*d, item, file);
  }
}

void WriteAnswers(const ObserverModel& m, std::ostringstream& out) {
  char b[96];
  for (const auto& [item, d] : m.answers) {
    out << "\n[answers." << toml::value<std::string>(item) << "]  # questionnaire item " << item
        << (d.normal() ? ": mean and sd, in its unit\n" : ": relative weight of each answer\n");
    if (d.normal()) {
      std::snprintf(b, sizeof b, "mean = %.10g\nsd = %.10g\n", d.mean, d.sd);
      out << b;
      continue;
    }
    for (const auto& [answer, w] : d.weights) {
      std::snprintf(b, sizeof b, " = %.10g\n", w);
      out << toml::value<std::string>(answer) << b;
    }
  }
}

}  // namespace

ObserverModel ReadObserverModel(const std::filesystem::path& path) {
  const std::string file = path.string();
  if (!std::filesystem::is_regular_file(path)) throw InputError(file, 0, "no such observer file");
  const toml::table root = protocol::fields::ParseFile(file);
  ObserverModel m;
  m.file = file;
  for (auto&& [k, v] : root) {
    const std::string name(k.str());
    if (!v.is_table()) throw InputError(file, Line(v), "'" + name + "' must be a table");
    if (name == "worth") {  // NAME = LOGODDS, or [worth.QUESTION] tables of them
      for (auto&& [c, w] : *v.as_table()) {
        const std::string key(c.str());
        if (const toml::table* q = w.as_table()) {
          for (auto&& [qc, qw] : *q)
            m.question_worth[key][std::string(qc.str())] = Number(qw, file, std::string(qc.str()));
          continue;
        }
        m.worth[key] = Number(w, file, key);
      }
      continue;
    }
    if (name == "rater") {  // rating designs' raters
      ReadRaterTable(*v.as_table(), file, m.rater);
      continue;
    }
    if (name == "answers") {  // [answers.ITEM] tables
      ReadAnswers(*v.as_table(), file, m);
      continue;
    }
    const Section* s = nullptr;
    for (const Section& section : Sections())
      if (name == section.name) s = &section;
    if (!s) throw InputError(file, Line(v), "unknown table [" + name + "]");
    ReadSection(*v.as_table(), *s, file, m);
  }
  return m;
}

void WriteObserverModel(const ObserverModel& m, const std::filesystem::path& path,
                        const std::string& comment) {
  std::ostringstream out;
  std::istringstream lines(comment);
  for (std::string line; std::getline(lines, line);) out << "# " << line << "\n";
  out << "# The observer model of facestudy's simulated participants "
         "(runner/simulate/observer.h).\n";
  char b[96];
  for (const Section& s : Sections()) {
    out << "\n[" << s.name << "]\n";
    for (const Field& f : s.fields) {
      std::snprintf(b, sizeof b, "%s = %.6g\n", f.key, m.*(f.value));
      out << b;
    }
  }
  if (!m.worth.empty()) {
    out << "\n[worth]  # log-odds, designs other than A against B\n";
    for (const auto& [name, w] : m.worth) {
      std::snprintf(b, sizeof b, " = %.6g\n", w);
      out << toml::value<std::string>(name) << b;
    }
  }
  for (const auto& [question, worths] : m.question_worth) {  // over [worth] for that question
    out << "\n[worth." << toml::value<std::string>(question)
        << "]  # log-odds, the answers to question " << question << "\n";
    for (const auto& [name, w] : worths) {
      std::snprintf(b, sizeof b, " = %.6g\n", w);
      out << toml::value<std::string>(name) << b;
    }
  }
  if (m.rater.Differs()) WriteRaterTable(m.rater, out);
  WriteAnswers(m, out);
  WriteFileAtomically(path, out.str());
}

}  // namespace facestudy::simulate
