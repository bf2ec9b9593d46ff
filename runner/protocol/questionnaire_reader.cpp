#include "runner/protocol/questionnaire_reader.h"

#include <algorithm>
#include <cmath>
#include <tuple>
#include <utility>
#include <vector>

#include "facestudy/common/input_error.h"
#include "facestudy/common/names.h"
#include "facestudy/common/number_text.h"
#include "facestudy/formats/questionnaire.h"
#include "runner/protocol/toml_fields.h"

namespace facestudy::protocol {

namespace {

using fields::Get;
using fields::Line;
using fields::OnlyKeys;

constexpr size_t kMaxUnitLength = 32;   // characters of a number item's unit
constexpr double kMaxScaleBound = 1e6;  // a scale's points, in magnitude

std::string Bound(double v) {
  return ReportNumber("%.10g", v);
}

bool HasControl(const std::string& s) {
  return std::any_of(s.begin(), s.end(), [](char c) {
    const auto u = static_cast<unsigned char>(c);
    return u < 0x20 || u == 0x7f;
  });
}

// "a number item", "a choice item": for the messages.
std::string Kind(const QuestionnaireItem& q) {
  return "'" + q.id + "' is a " + q.type + " item";
}

// The node of `key` in item table `t`; an InputError at its line when the item's type does
// not take it (`for_types` says which do, "a number item").
const toml::node* KeyOf(const toml::table& t, const char* key, bool takes, const char* for_types,
                        const QuestionnaireItem& q, const std::string& file) {
  const toml::node* n = t.get(key);
  if (n && !takes)
    throw InputError(file, Line(*n),
                     "'" + std::string(key) + "' is for " + for_types + ", and " + Kind(q));
  return n;
}

// The strings of array `n` (its key `key`): each without control characters, 1 to `max`
// characters unless `empty_ok`.
std::vector<std::pair<std::string, int>> Strings(const toml::node& n, const char* key, size_t max,
                                                 bool empty_ok, const std::string& file) {
  const toml::array* a = n.as_array();
  if (!a) throw InputError(file, Line(n), std::string(key) + " must be an array of strings");
  std::vector<std::pair<std::string, int>> out;
  for (const auto& x : *a) {
    if (!x.is_string()) throw InputError(file, Line(x), std::string(key) + " must be strings");
    const std::string v = *x.value<std::string>();
    if ((v.empty() && !empty_ok) || v.size() > max || HasControl(v))
      throw InputError(file, Line(x),
                       std::string(key) + " '" + Printable(v) + "' must be " +
                           (empty_ok ? "0" : "1") + " to " + std::to_string(max) +
                           " characters without control characters");
    out.emplace_back(v, Line(x));
  }
  return out;
}

// options (choice only; required there), each once.
void ReadOptions(const toml::table& t, const std::string& file, QuestionnaireItem& q) {
  const toml::node* o = KeyOf(t, "options", q.type == "choice", "a choice item", q, file);
  if (o)
    for (const auto& [v, line] : Strings(*o, "options", formats::kMaxTextAnswer, false, file)) {
      if (std::find(q.options.begin(), q.options.end(), v) != q.options.end())
        throw InputError(
            file, line,
            "option '" + v + "' of '" + q.id + "' is listed twice: each answer must be told apart");
      q.options.push_back(v);
    }
  if (q.type == "choice" && q.options.empty())
    throw InputError(file, o ? Line(*o) : Line(*t.get(t.get("type") ? "type" : "id")),
                     "a choice item needs options");
}

// minimum, maximum (number and scale): finite, minimum below maximum; a scale's whole and
// at most kMaxScalePoints apart.
void ReadBounds(const toml::table& t, const std::string& file, QuestionnaireItem& q) {
  const bool takes = q.numeric();
  const toml::node* lo = KeyOf(t, "minimum", takes, "a number or scale item", q, file);
  const toml::node* hi = KeyOf(t, "maximum", takes, "a number or scale item", q, file);
  if (!takes) return;
  for (const auto& [n, key, v] :
       {std::tuple{lo, "minimum", &q.minimum}, std::tuple{hi, "maximum", &q.maximum}}) {
    if (!n) continue;
    *v = Get<double>(t, file, key, NAN);
    if (!std::isfinite(*v))
      throw InputError(file, Line(*n), std::string(key) + " must be a finite number");
    if (q.type == "scale" && (*v != std::floor(*v) || std::abs(*v) > kMaxScaleBound))
      throw InputError(file, Line(*n),
                       std::string(key) + " " + Bound(*v) + " of scale '" + q.id +
                           "' must be a whole number (its points are the whole numbers from "
                           "minimum to maximum)");
  }
  const int line = hi ? Line(*hi) : lo ? Line(*lo) : Line(t);
  const std::string range = Bound(q.Minimum()) + " to " + Bound(q.Maximum());
  if (q.Minimum() >= q.Maximum())
    throw InputError(file, line,
                     "the minimum of '" + q.id + "' (" + Bound(q.Minimum()) +
                         ") must be below its maximum (" + Bound(q.Maximum()) + ")" +
                         (lo && hi ? "" : "; the other is its default"));
  const double points = q.Maximum() - q.Minimum() + 1;
  if (q.type == "scale" && points > formats::kMaxScalePoints)
    throw InputError(file, line,
                     "scale '" + q.id + "' of " + range + " has " + Bound(points) +
                         " points; at most " + std::to_string(formats::kMaxScalePoints) +
                         " can be answered (the digit keys 1-9)");
}

// labels (scale only): 2 (its ends) or one per point; unit (number only).
void ReadLabelsAndUnit(const toml::table& t, const std::string& file, QuestionnaireItem& q) {
  if (const toml::node* l = KeyOf(t, "labels", q.type == "scale", "a scale item", q, file)) {
    for (const auto& [v, line] : Strings(*l, "labels", formats::kMaxTextAnswer, true, file))
      q.labels.push_back(v);
    const size_t points = q.choices().size();
    if (q.labels.size() != 2 && q.labels.size() != points)
      throw InputError(file, Line(*l),
                       std::to_string(q.labels.size()) + " labels for scale '" + q.id + "' of " +
                           std::to_string(points) + " points (" + Bound(q.Minimum()) + " to " +
                           Bound(q.Maximum()) + "): give 2 (its ends) or " +
                           std::to_string(points) + " (one per point)");
  }
  if (const toml::node* u = KeyOf(t, "unit", q.type == "number", "a number item", q, file)) {
    q.unit = Get<std::string>(t, file, "unit", "");
    if (q.unit.size() > kMaxUnitLength || HasControl(q.unit))
      throw InputError(file, Line(*u),
                       "unit must be at most " + std::to_string(kMaxUnitLength) +
                           " characters without control characters");
  }
}

QuestionnaireItem ReadItem(const toml::table& t, const std::string& file,
                           const std::vector<QuestionnaireItem>& earlier) {
  OnlyKeys(t, file, "[[questionnaire]]",
           {"id", "prompt", "type", "options", "unit", "minimum", "maximum", "labels"});
  QuestionnaireItem q;
  q.id = Get<std::string>(t, file, "id", "", true);
  CheckLabel(q.id, "questionnaire id", file, Line(*t.get("id")));
  for (const QuestionnaireItem& e : earlier)
    if (e.id == q.id)
      throw InputError(
          file, Line(*t.get("id")),
          "questionnaire id '" + q.id + "' is used twice: each answer is stored under its id");
  q.prompt = Get<std::string>(t, file, "prompt", q.id);
  q.type = Get<std::string>(t, file, "type", "choice");
  if (q.type != "choice" && q.type != "number" && q.type != "scale" && q.type != "text")
    throw InputError(file, Line(*t.get("type")),
                     "type '" + Printable(q.type) +
                         "' is not known: type must be choice, number, scale or text");
  ReadOptions(t, file, q);
  ReadBounds(t, file, q);
  ReadLabelsAndUnit(t, file, q);
  return q;
}

}  // namespace

void ReadQuestionnaire(const toml::table& root, const std::string& file, Protocol& p) {
  const toml::node* q = root.get("questionnaire");
  if (!q) return;
  const toml::array* arr = q->as_array();
  if (!arr)
    throw InputError(file, Line(*q),
                     "questionnaire must be an array of tables ([[questionnaire]])");
  for (const auto& item : *arr) {
    const toml::table* t = item.as_table();
    if (!t) throw InputError(file, Line(item), "questionnaire entries must be tables");
    p.questionnaire.push_back(ReadItem(*t, file, p.questionnaire));
  }
}

}  // namespace facestudy::protocol
