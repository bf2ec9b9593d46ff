#pragma once
// A study's questionnaire item as the protocol declares it ([[questionnaire]]) and the
// store, the export, the analysis and the simulated participants read it: one definition
// of what an item is and which answers it takes.
//
// Types:
//   choice  one of `options` (text);
//   number  a number in [minimum, maximum] (defaults 0 and 1,000,000), in `unit` (free
//           text, "years"; empty when it has none);
//   scale   an integer from minimum to maximum (defaults 1 and 5, at most 9 points: the
//           window takes a scale's answer from the digit keys 1-9); `labels` either one
//           per point, or two: the minimum's and the maximum's ("none at all", "expert");
//           empty: the points are shown as numbers;
//   text    free text, at most kMaxTextAnswer bytes without control characters (UTF-8
//           from the page; the window types ASCII letters, digits and spaces).

#include <cmath>
#include <optional>
#include <string>
#include <vector>

namespace facestudy::formats {

inline constexpr size_t kMaxTextAnswer = 64;  // bytes of a text answer (the page's limit)
inline constexpr int kMaxScalePoints = 9;     // the digit keys 1-9

struct QuestionnaireItem {
  std::string id, prompt;
  std::string type = "choice";            // choice, number, scale, text
  std::vector<std::string> options = {};  // choice: the answers, in order
  std::string unit = {};                  // number: its unit ("years"); empty: none
  // number: the range (defaults 0 and 1e6); scale: the first and last point (1 and 5).
  double minimum = NAN, maximum = NAN;
  std::vector<std::string> labels = {};  // scale: one per point, or the two ends

  // The answers it takes, as stored: its options, the scale's points as text ("1" to
  // "5"); empty for number and text items (any value in range).
  std::vector<std::string> choices() const;
  // The label of choice `i` of choices(), alone: a scale point's label ("none at all";
  // "" for a point without one: the middle points of a scale labelled at its ends); for a
  // choice item its option. "" for `i` past the end.
  std::string ChoiceLabel(size_t i) const;
  // What the screen shows for choice `i` of choices(): the option; for a scale the point
  // and its label when it has one ("1 - none at all", "3", "5 - expert").
  std::string ChoiceText(size_t i) const;
  // A number item's declared range and unit in words, for its prompt: "18 to 99 years",
  // "18 to 99", "years"; "" for a number item that declares neither, and for other types.
  std::string RangeText() const;
  // The range a number or scale answer must lie in: [Minimum(), Maximum()].
  double Minimum() const;
  double Maximum() const;
  // The answer as a number: a number or scale answer's value; nullopt for an answer
  // that is not one (or for a choice or text item).
  std::optional<double> NumericValue(const std::string& answer) const;
  // "" when `answer` is one this item takes, else the problem in words ("must be a
  // number from 0 to 120", "is not one of its options: female, male, other").
  std::string CheckAnswer(const std::string& answer) const;
  bool numeric() const { return type == "number" || type == "scale"; }
};

}  // namespace facestudy::formats
