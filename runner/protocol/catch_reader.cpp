#include "runner/protocol/catch_reader.h"

#include "facestudy/common/input_error.h"
#include "runner/protocol/toml_fields.h"

namespace facestudy::protocol {

void ReadCatch(const toml::table& root, const std::string& file, Protocol& p) {
  if (!root.get("catch")) return;
  const toml::table& t = fields::Table(root, file, "catch", false);
  fields::OnlyKeys(t, file, "[catch]", {"per_block", "kind"});
  if (p.design.ratings())
    throw InputError(file, fields::Line(t),
                     "[catch] goes with pairs and XAB designs: a rating design's catch trials "
                     "(a clip of known quality) are not built yet");
  CatchTrials c;
  c.line = fields::Line(t);
  const int per_block = fields::Get<int>(t, file, "per_block", 0, true);
  if (per_block < 1 || per_block > kMaxCatchPerBlock)
    throw InputError(file, fields::Line(*t.get("per_block")),
                     "per_block must be 1 to " + std::to_string(kMaxCatchPerBlock) +
                         " (catch trials in every block; it is " + std::to_string(per_block) + ")");
  c.per_block = per_block;
  const bool xab = p.design.xab();
  c.kind = fields::Get<std::string>(t, file, "kind", xab ? kIdenticalCondition : kFrozenCondition);
  const int kind_line = t.get("kind") ? fields::Line(*t.get("kind")) : c.line;
  if (c.kind != kFrozenCondition && c.kind != kIdenticalCondition && c.kind != kOffsetCondition)
    throw InputError(file, kind_line,
                     "kind = \"" + c.kind +
                         "\": a catch trial is kind = \"frozen\" (a clip against the same clip "
                         "frozen on its first frame, for a pairs design), \"offset\" (a clip "
                         "against the same clip 400 ms out of sync with its sound, for a pairs "
                         "design with sound) or \"identical\" (a candidate identical to the "
                         "reference, for an XAB design)");
  if (c.kind == kIdenticalCondition && !xab)
    throw InputError(file, kind_line,
                     "kind = \"identical\" needs an XAB design ([design] kind = \"xab\"), where "
                     "a candidate can be the reference itself; a pairs design takes kind = "
                     "\"frozen\" (a clip against the same clip frozen on its first frame)");
  if ((c.kind == kFrozenCondition || c.kind == kOffsetCondition) && xab)
    throw InputError(file, kind_line,
                     "kind = \"" + c.kind +
                         "\" needs a pairs design; an XAB design takes kind = \"identical\" (a "
                         "candidate identical to the reference)");
  p.catch_trials = c;
}

}  // namespace facestudy::protocol
