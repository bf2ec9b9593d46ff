#include "runner/simulate/rater_file.h"

#include <cmath>
#include <cstdio>
#include <vector>

#include "facestudy/common/input_error.h"
#include "runner/protocol/toml_fields.h"

namespace facestudy::simulate {

namespace {

using protocol::fields::Line;

struct Key {
  const char* name;
  double RaterModel::*value;
  double low;  // the least allowed value (no upper bound)
};

const std::vector<Key>& Keys() {
  static const std::vector<Key> kKeys = {
      {"bias_sd", &RaterModel::bias_sd, 0},
      {"inconsistency", &RaterModel::inconsistency, 0},
      {"inconsistency_spread", &RaterModel::inconsistency_spread, 0},
      {"item_sd", &RaterModel::item_sd, 0},
      {"rt_mu", &RaterModel::rt_mu, -INFINITY},
      {"rt_sigma", &RaterModel::rt_sigma, 0},
      {"rt_tau", &RaterModel::rt_tau, 0},
  };
  return kKeys;
}

double Number(const toml::node& n, const std::string& file, const std::string& key) {
  return protocol::fields::FiniteNumber(n, file, key);
}

double Quality(const toml::node& n, const std::string& file, const std::string& key) {
  const double q = Number(n, file, key);
  if (q < 0 || q > 1)
    throw InputError(file, Line(n),
                     "quality '" + key + "' must be a fraction of the scale, from 0 to 1");
  return q;
}

void ReadQualities(const toml::table& t, const std::string& file, RaterModel& m) {
  for (auto&& [k, v] : t) {
    const std::string name(k.str());
    if (const toml::table* q = v.as_table()) {  // [rater.quality.QUESTION]
      for (auto&& [c, x] : *q)
        m.question_quality[name][std::string(c.str())] = Quality(x, file, std::string(c.str()));
      continue;
    }
    m.quality[name] = Quality(v, file, name);
  }
}

}  // namespace

void ReadRaterTable(const toml::table& t, const std::string& file, RaterModel& m) {
  for (auto&& [k, v] : t) {
    const std::string key(k.str());
    if (key == "quality") {
      const toml::table* q = v.as_table();
      if (!q) throw InputError(file, Line(v), "'quality' must be a table ([rater.quality])");
      ReadQualities(*q, file, m);
      continue;
    }
    const Key* found = nullptr;
    for (const Key& c : Keys())
      if (key == c.name) found = &c;
    if (!found) throw InputError(file, Line(v), "unknown key '" + key + "' in [rater]");
    const double x = Number(v, file, key);
    if (x < found->low)
      throw InputError(file, Line(v), "'" + key + "' = " + std::to_string(x) + " is out of range");
    m.*(found->value) = x;
  }
}

void WriteRaterTable(const RaterModel& m, std::ostream& out) {
  char b[96];
  out << "\n[rater]  # rating designs: fractions of the scale, times in s (rater.h)\n";
  for (const Key& k : Keys()) {
    std::snprintf(b, sizeof b, "%s = %.6g\n", k.name, m.*(k.value));
    out << b;
  }
  auto qualities = [&](const std::map<std::string, double>& qs) {
    for (const auto& [name, q] : qs) {
      std::snprintf(b, sizeof b, " = %.6g\n", q);
      out << toml::value<std::string>(name) << b;
    }
  };
  if (!m.quality.empty()) {
    out << "\n[rater.quality]\n";
    qualities(m.quality);
  }
  for (const auto& [question, qs] : m.question_quality) {
    out << "\n[rater.quality." << toml::value<std::string>(question) << "]\n";
    qualities(qs);
  }
}

}  // namespace facestudy::simulate
