#include "facestudy/formats/questionnaire.h"

#include <algorithm>
#include <cstdlib>

#include "facestudy/common/number_text.h"

namespace facestudy::formats {

namespace {

// The value of `text` when the whole of it is a finite number ("27", "3.5"), else nullopt.
// Written in decimal: no blanks, no hexadecimal, no "inf" or "nan".
std::optional<double> WholeNumber(const std::string& text) {
  if (text.empty() || text.size() > 32) return std::nullopt;
  if (text.find_first_not_of("0123456789+-.eE") != std::string::npos) return std::nullopt;
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (end != text.c_str() + text.size() || !std::isfinite(v)) return std::nullopt;
  return v;
}

// A bound for people: "18", "0.5", "1000000" (never "1e+06").
std::string BoundText(double v) {
  return ReportNumber("%.10g", v);
}

std::string Joined(const std::vector<std::string>& v) {
  std::string out;
  for (const auto& s : v) out += (out.empty() ? "" : ", ") + s;
  return out;
}

}  // namespace

double QuestionnaireItem::Minimum() const {
  if (std::isfinite(minimum)) return minimum;
  return type == "scale" ? 1 : 0;
}

double QuestionnaireItem::Maximum() const {
  if (std::isfinite(maximum)) return maximum;
  return type == "scale" ? 5 : 1e6;
}

std::vector<std::string> QuestionnaireItem::choices() const {
  if (type == "choice") return options;
  std::vector<std::string> out;
  if (type == "scale")
    for (int v = static_cast<int>(Minimum()); v <= static_cast<int>(Maximum()); ++v)
      out.push_back(std::to_string(v));
  return out;
}

std::string QuestionnaireItem::ChoiceLabel(size_t i) const {
  const std::vector<std::string> c = choices();
  if (i >= c.size()) return "";
  if (type != "scale") return c[i];
  if (labels.size() == c.size()) return labels[i];
  if (labels.size() == 2 && i == 0) return labels[0];
  if (labels.size() == 2 && i + 1 == c.size()) return labels[1];
  return "";
}

std::string QuestionnaireItem::ChoiceText(size_t i) const {
  const std::vector<std::string> c = choices();
  if (i >= c.size()) return "";
  const std::string label = ChoiceLabel(i);
  if (type != "scale" || label.empty()) return c[i];
  return c[i] + " - " + label;
}

std::string QuestionnaireItem::RangeText() const {
  if (type != "number") return "";
  std::string range;
  if (std::isfinite(minimum) || std::isfinite(maximum))
    range = BoundText(Minimum()) + " to " + BoundText(Maximum());
  if (unit.empty()) return range;
  return range.empty() ? unit : range + " " + unit;
}

std::optional<double> QuestionnaireItem::NumericValue(const std::string& answer) const {
  if (!numeric()) return std::nullopt;
  return WholeNumber(answer);
}

std::string QuestionnaireItem::CheckAnswer(const std::string& answer) const {
  if (type == "text") {
    if (answer.size() > kMaxTextAnswer)
      return "is longer than " + std::to_string(kMaxTextAnswer) + " characters";
    // The page sends what a participant types, accents included (UTF-8): only control
    // characters, which no table could hold, are refused.
    for (const char c : answer)
      if (static_cast<unsigned char>(c) < 0x20 || static_cast<unsigned char>(c) == 0x7f)
        return "holds a control character (a tab or a line break)";
    return "";
  }
  if (type == "number") {
    const std::optional<double> v = WholeNumber(answer);
    if (!v || *v < Minimum() || *v > Maximum())
      return "must be a number from " + BoundText(Minimum()) + " to " + BoundText(Maximum()) +
             (unit.empty() ? "" : " " + unit);
    return "";
  }
  const std::vector<std::string> c = choices();
  if (std::find(c.begin(), c.end(), answer) == c.end())
    return "is not one of its options: " + Joined(c);
  return "";
}

}  // namespace facestudy::formats
