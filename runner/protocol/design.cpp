#include "runner/protocol/design.h"

#include <algorithm>

#include "facestudy/common/input_error.h"
#include "facestudy/common/names.h"
#include "runner/protocol/rating_reader.h"
#include "runner/protocol/toml_fields.h"

namespace facestudy::protocol {

namespace {

using fields::Get;
using fields::Line;
using fields::OnlyKeys;
using fields::Table;

// One condition name of [design], checked as a label.
std::string ConditionName(const toml::node& n, const std::string& file) {
  if (!n.is_string()) throw InputError(file, Line(n), "a condition must be a string");
  const std::string name = *n.value<std::string>();
  CheckLabel(name, "condition", file, Line(n));
  return name;
}

// A question's prompt: shown on one or two lines of the window's text.
void CheckPrompt(const std::string& prompt, const std::string& file, int line) {
  if (prompt.size() > 200)
    throw InputError(file, line,
                     "question is longer than 200 characters: it is shown on one or two lines");
  for (const char c : prompt)
    if (static_cast<unsigned char>(c) < 0x20 || static_cast<unsigned char>(c) > 0x7e)
      throw InputError(file, line,
                       "question holds a character the window's text cannot show (use "
                       "printable ASCII)");
}

// [[design.question]]: id and prompt of each question, asked in turn on every trial.
void ReadQuestions(const toml::array& a, const std::string& file, Design& d) {
  for (const auto& n : a) {
    const toml::table* q = n.as_table();
    if (!q)
      throw InputError(file, Line(n),
                       "question is a text, or [[design.question]] tables with id and prompt");
    OnlyKeys(*q, file, "[[design.question]]",
             {"id", "prompt", "scale", "points", "lowest", "labels", "min", "max"});
    Question x;
    x.line = Line(*q);
    x.scale = ReadScale(*q, file, d);
    x.id = Get<std::string>(*q, file, "id", "", true);
    CheckId(x.id, "question id", file, Line(*q->get("id")));
    x.prompt = Get<std::string>(*q, file, "prompt", "", true);
    CheckPrompt(x.prompt, file, Line(*q->get("prompt")));
    if (x.prompt.empty()) throw InputError(file, Line(*q->get("prompt")), "prompt is empty");
    for (const Question& earlier : d.questions)
      if (earlier.id == x.id)
        throw InputError(file, Line(*q->get("id")),
                         "question id '" + x.id + "' is used twice (also on line " +
                             std::to_string(earlier.line) +
                             "): each answer is stored under its id");
    d.questions.push_back(x);
  }
  if (d.questions.empty()) throw InputError(file, d.line, "[[design.question]] lists no question");
  if (static_cast<int>(d.questions.size()) > kMaxQuestions)
    throw InputError(file, d.questions[kMaxQuestions].line,
                     "more than " + std::to_string(kMaxQuestions) + " questions of one trial");
  d.question = d.questions.front().prompt;
}

// A rating design's conditions (default every one of the set's), reference (dcr: needed,
// shown before each clip) and play_through; pairs and layout are for choices.
void ReadRatingDesign(const toml::table& t, const std::string& file, Design& d) {
  for (const char* key : {"pairs", "layout"})
    if (const toml::node* n = t.get(key))
      throw InputError(file, Line(*n),
                       std::string(key) +
                           " goes with kind = \"pairs\" or \"xab\"; a rating "
                           "design rates its conditions one clip at a time");
  if (const toml::node* c = t.get("conditions")) {
    if (!c->is_array() || c->as_array()->empty())
      throw InputError(file, Line(*c), "conditions must be a list of the set's conditions");
    for (const auto& x : *c->as_array()) {
      d.rated.push_back(ConditionName(x, file));
      if (std::count(d.rated.begin(), d.rated.end(), d.rated.back()) > 1)
        throw InputError(file, Line(x), "the condition '" + d.rated.back() + "' is listed twice");
    }
  }
  d.play_through = Get<bool>(t, file, "play_through", true);
  if (const toml::node* r = t.get("reference")) {
    if (d.kind == "acr")
      throw InputError(file, Line(*r),
                       "reference goes with kind = \"dcr\" (shown before each clip); an ACR "
                       "design rates a hidden reference as one of its conditions");
    d.reference = ConditionName(*r, file);
  } else if (d.kind == "dcr") {
    throw InputError(file, d.line,
                     "kind = \"dcr\" needs reference = \"NAME\": the condition each clip is "
                     "shown after and judged against");
  } else if (d.mushra()) {
    throw InputError(file, d.line,
                     "kind = \"mushra\" needs reference = \"NAME\": the condition shown "
                     "labelled, and hidden among the rated clips");
  }
  if (std::find(d.rated.begin(), d.rated.end(), d.reference) != d.rated.end() && d.kind != "acr")
    throw InputError(file, d.line,
                     "the reference '" + d.reference + "' cannot be rated against itself" +
                         (d.mushra() ? " (it is hidden among the clips anyway)" : ""));
  ReadAnchors(t, file, d);
}

// [design]'s layout (xab only) and question (default kXabQuestion for xab, none for pairs).
void ReadPresentation(const toml::table& t, const std::string& file, Design& d) {
  if (const toml::node* l = t.get("layout")) {
    if (!d.xab())
      throw InputError(file, Line(*l),
                       "layout goes with kind = \"xab\" (where the reference clip is shown)");
    d.layout = Get<std::string>(t, file, "layout", d.layout);
    if (d.layout != "reference_above" && d.layout != "reference_between")
      throw InputError(file, Line(*l),
                       "layout must be \"reference_above\" or \"reference_between\"");
  }
  const toml::node* q = t.get("question");
  if (q && q->is_array()) {
    ReadQuestions(*q->as_array(), file, d);
    return;
  }
  if (d.ratings()) {  // one question of the kind's scale, its prompt the design's question
    Question x = DefaultRatingQuestion(d);
    x.prompt = Get<std::string>(t, file, "question", x.prompt);
    CheckPrompt(x.prompt, file, q ? Line(*q) : d.line);
    d.questions = {x};
    d.question = x.prompt;
    return;
  }
  d.question = Get<std::string>(t, file, "question", d.xab() ? kXabQuestion : "");
  CheckPrompt(d.question, file, q ? Line(*q) : 0);
  d.questions = {{d.xab() ? kXabQuestionId : kPairsQuestionId, d.question, q ? Line(*q) : d.line}};
}

}  // namespace

void ReadDesign(const toml::table& root, const std::string& file, Protocol& p) {
  const toml::node* node = root.get("design");
  if (!node) {  // the paper's design: one question, no prompt over the clips
    p.design.questions = {{kPairsQuestionId, "", 0}};
    return;
  }
  const toml::table& t = Table(root, file, "design", false);
  Design& d = p.design;
  d.given = true, d.line = Line(t);
  OnlyKeys(t, file, "[design]",
           {"kind", "pairs", "reference", "layout", "question", "conditions", "play_through",
            "anchors"});
  d.kind = Get<std::string>(t, file, "kind", "pairs");
  if (d.kind != "pairs" && d.kind != "xab" && !d.ratings())
    throw InputError(file, Line(*t.get("kind")),
                     "kind = \"" + d.kind +
                         "\": a design is kind = \"pairs\" (2AFC between two conditions of "
                         "one item), \"xab\" (two candidates against the item's reference), "
                         "\"acr\" (one clip rated on a scale), \"dcr\" (a clip's impairment "
                         "against the reference rated) or \"mushra\" (every condition's clip "
                         "rated at once against the labelled reference)");
  ReadPresentation(t, file, d);
  if (d.ratings()) {
    ReadRatingDesign(t, file, d);
    return;
  }
  for (const char* key : {"conditions", "play_through", "anchors"})
    if (const toml::node* n = t.get(key))
      throw InputError(file, Line(*n),
                       std::string(key) + " goes with kind = \"acr\", \"dcr\" or \"mushra\"");
  const toml::node* pairs = t.get("pairs");
  if (pairs && pairs->is_array()) {
    d.pairs = "list";
    for (const auto& x : *pairs->as_array()) {
      const toml::array* two = x.as_array();
      if (!two || two->size() != 2)
        throw InputError(file, Line(x), "each listed pair must be two conditions, [\"X\", \"Y\"]");
      std::pair<std::string, std::string> q{ConditionName((*two)[0], file),
                                            ConditionName((*two)[1], file)};
      if (q.first == q.second)
        throw InputError(file, Line(x), "the pair compares '" + q.first + "' with itself");
      for (const auto& e : d.listed)
        if ((e.first == q.first && e.second == q.second) ||
            (e.first == q.second && e.second == q.first))
          throw InputError(file, Line(x),
                           "the pair '" + q.first + "', '" + q.second + "' is listed twice");
      d.listed.push_back(q);
    }
    if (d.listed.empty()) throw InputError(file, Line(*pairs), "pairs lists no pair");
  } else {
    d.pairs = Get<std::string>(t, file, "pairs", "all");
  }
  if (d.pairs != "all" && d.pairs != "reference" && d.pairs != "list")
    throw InputError(file, Line(*pairs),
                     "pairs must be \"all\", \"reference\" or a list of condition pairs");
  if (const toml::node* r = t.get("reference")) {
    if (d.pairs != "reference")
      throw InputError(file, Line(*r), "reference goes with pairs = \"reference\"");
    d.reference = ConditionName(*r, file);
  } else if (d.pairs == "reference") {
    throw InputError(file, Line(*pairs), "pairs = \"reference\" needs reference = \"NAME\"");
  }
}

// The design's condition pairs over the set's conditions; a condition the set lacks is
// an error naming the protocol's [design] line and the set's conditions.
std::vector<std::pair<std::string, std::string>> ConditionPairs(const Protocol& p,
                                                                const formats::StimulusManifest& m,
                                                                const std::string& manifest) {
  const Design& d = p.design;
  const std::vector<std::string>& have = m.conditions;
  auto check = [&](const std::string& c) {
    if (std::find(have.begin(), have.end(), c) != have.end()) return;
    std::string list;
    for (const auto& h : have) list += (list.empty() ? "" : ", ") + h;
    throw InputError(p.file.string(), d.line,
                     "[design] names the condition '" + c + "', which " + manifest +
                         " does not have (its conditions: " + list + ")");
  };
  std::vector<std::pair<std::string, std::string>> out;
  if (d.ratings()) {  // (rated condition, the reference it is shown after, or "")
    if (!d.reference.empty()) check(d.reference);
    for (const auto& c : d.rated.empty() ? have : d.rated) {
      check(c);
      if (c != d.reference) out.push_back({c, d.reference});
    }
    return out;
  }
  if (d.pairs == "list") {
    for (const auto& [a, b] : d.listed) check(a), check(b);
    return d.listed;
  }
  if (d.pairs == "reference") {
    check(d.reference);
    for (const auto& c : have)
      if (c != d.reference) out.push_back({d.reference, c});
    return out;
  }
  for (size_t i = 0; i < have.size(); ++i)
    for (size_t j = i + 1; j < have.size(); ++j) out.push_back({have[i], have[j]});
  return out;
}

}  // namespace facestudy::protocol
