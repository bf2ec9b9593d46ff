#include "runner/protocol/analysis_reader.h"

#include <algorithm>

#include "facestudy/common/input_error.h"
#include "runner/protocol/toml_fields.h"

namespace facestudy::protocol {

namespace {

using fields::Get;
using fields::Line;
using fields::OnlyKeys;
using fields::Table;

// The stimulus metrics every set made by `facestudy stimuli` has, by their column names.
const std::vector<std::string> kMetrics = {"duration_s", "head_speed_mm_s", "mesh_difference_mm"};

const QuestionnaireItem* FindItem(const Protocol& p, const std::string& id) {
  for (const QuestionnaireItem& q : p.questionnaire)
    if (q.id == id) return &q;
  return nullptr;
}

// Checks one questionnaire side of a correlation: a number or scale item, or "ITEM=LEVEL"
// of a choice item and one of its options. `must` false: a name that is no item passes
// (a metric or covariate, checked later).
void CheckItem(const Protocol& p, const std::string& name, bool must, const std::string& file,
               int line) {
  const size_t eq = name.find('=');
  const std::string id = name.substr(0, eq);
  const QuestionnaireItem* q = FindItem(p, id);
  if (!q) {
    if (must || eq != std::string::npos)
      throw InputError(file, line,
                       "correlations name '" + id +
                           "', which the questionnaire does not have (a correlation of two names "
                           "is of two questionnaire items)");
    return;
  }
  if (eq != std::string::npos) {
    const std::string level = name.substr(eq + 1);
    if (q->type != "choice")
      throw InputError(file, line,
                       "'" + name +
                           "': ITEM=LEVEL is the indicator of a choice item's answer, "
                           "and '" +
                           id + "' is a " + q->type + " item");
    if (std::find(q->options.begin(), q->options.end(), level) == q->options.end())
      throw InputError(file, line,
                       "'" + name + "': '" + level + "' is not an option of '" + id + "'");
    return;
  }
  if (!q->numeric())
    throw InputError(file, line,
                     "'" + id + "' is a " + q->type +
                         " item: a correlation takes a number or scale item, or ITEM=LEVEL of a "
                         "choice item");
}

std::vector<study::CorrelationSpec> ReadCorrelations(const toml::node& n, const std::string& file,
                                                     const Protocol& p) {
  const toml::array* a = n.as_array();
  if (!a) throw InputError(file, Line(n), "correlations must be an array");
  std::vector<study::CorrelationSpec> out;
  for (const auto& e : *a) {
    study::CorrelationSpec c;
    c.line = Line(e);
    if (e.is_string()) {
      c.x = *e.value<std::string>();
      CheckItem(p, c.x, false, file, c.line);
    } else if (const toml::array* two = e.as_array();
               two && two->size() == 2 && (*two)[0].is_string() && (*two)[1].is_string()) {
      c.x = *(*two)[0].value<std::string>(), c.y = *(*two)[1].value<std::string>();
      CheckItem(p, c.x, true, file, c.line), CheckItem(p, c.y, true, file, c.line);
      if (c.x == c.y) throw InputError(file, c.line, "'" + c.x + "' is correlated with itself");
    } else {
      throw InputError(file, c.line,
                       "a correlation is a name (with the preference) or two questionnaire "
                       "items [\"x\", \"y\"]");
    }
    for (const auto& o : out)
      if ((o.x == c.x && o.y == c.y) || (!c.y.empty() && o.x == c.y && o.y == c.x))
        throw InputError(file, c.line, "the correlation of '" + c.x + "' is listed twice");
    out.push_back(c);
  }
  return out;
}

}  // namespace

void ReadAnalysis(const toml::table& root, const std::string& file, Protocol& p) {
  study::AnalysisPlan& a = p.analysis;
  a.declared = true, a.study_name = p.name, a.questionnaire = p.questionnaire;
  a.kind = p.design.kind;
  for (const Question& q : p.design.questions) a.questions.push_back({q.id, q.prompt});
  const toml::table& t = Table(root, file, "analysis", false);
  OnlyKeys(t, file, "[analysis]",
           {"tails", "toward", "correction", "correlations", "paper", "figure5_item"});
  a.tails = Get<std::string>(t, file, "tails", "two");
  if (a.tails != "two" && a.tails != "one")
    throw InputError(file, Line(*t.get("tails")),
                     "tails = \"" + a.tails + "\": tests are \"two\"-tailed or \"one\"-tailed");
  a.toward = Get<std::string>(t, file, "toward", "");
  if (!a.toward.empty() && a.tails != "one")
    throw InputError(file, Line(*t.get("toward")),
                     "toward goes with tails = \"one\" (the direction a one-tailed test expects)");
  a.correction = Get<std::string>(t, file, "correction", "holm");
  if (a.correction != "holm" && a.correction != "bonferroni" && a.correction != "none")
    throw InputError(file, Line(*t.get("correction")),
                     "correction = \"" + a.correction +
                         "\": the family of pairs is corrected by \"holm\", \"bonferroni\" or "
                         "\"none\"");
  if (const toml::node* c = t.get("correlations")) a.correlations = ReadCorrelations(*c, file, p);
  a.paper = Get<bool>(t, file, "paper", false);
  a.figure5_item = Get<std::string>(t, file, "figure5_item", "");
  if (!a.figure5_item.empty() && !a.paper)
    throw InputError(file, Line(*t.get("figure5_item")),
                     "figure5_item goes with paper = true (the figure is the paper's)");
}

void CheckAnalysisAgainstSet(const Protocol& p, const formats::StimulusManifest& m,
                             const std::string& manifest) {
  const study::AnalysisPlan& a = p.analysis;
  if (!a.toward.empty()) {
    bool known = false;
    for (const auto& [x, y] : p.condition_pairs) known |= x == a.toward || y == a.toward;
    if (!known)
      throw InputError(p.file.string(), 0,
                       "[analysis] toward = \"" + a.toward +
                           "\" is no condition of the design over " + manifest);
  }
  if (!a.figure5_item.empty() && !m.Find(a.figure5_item))
    throw InputError(
        p.file.string(), 0,
        "[analysis] figure5_item = \"" + a.figure5_item + "\" is no item of " + manifest);
  if (!a.correlations) return;
  for (const study::CorrelationSpec& c : *a.correlations) {
    if (!c.y.empty() || FindItem(p, c.x) ||
        std::find(kMetrics.begin(), kMetrics.end(), c.x) != kMetrics.end())
      continue;
    bool covariate = false;
    for (const auto& e : m.expressions) covariate |= e.covariates.count(c.x) > 0;
    if (!covariate)
      throw InputError(p.file.string(), c.line,
                       "correlations name '" + c.x +
                           "', which is no questionnaire item, no stimulus metric (duration_s, "
                           "head_speed_mm_s, mesh_difference_mm) and no covariate of " +
                           manifest);
  }
}

}  // namespace facestudy::protocol
