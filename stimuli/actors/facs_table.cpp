#include "stimuli/actors/facs_table.h"

#include <algorithm>

#include "stimuli/model/facexmodel_convert.h"

namespace facestudy::actors {

namespace {

// Bilateral entries. "x_" means the pair x_L + x_R (each with the weight given).
struct Row {
  const char* label;
  const char* name;
  std::vector<ShapeTerm> terms;
  const char* note;
};

std::vector<ShapeTerm> Pair(const std::string& stem, double w = 1.0) {
  return {{stem + "_L", w}, {stem + "_R", w}};
}

std::vector<ShapeTerm> Join(std::vector<ShapeTerm> a, const std::vector<ShapeTerm>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

std::vector<Row> Rows() {
  return {
      {"AU01", "Inner Brow Raiser", Pair("browInnerUp"), ""},
      {"AU02", "Outer Brow Raiser", Pair("browOuterUp"), ""},
      {"AU04", "Brow Lowerer", Pair("browDown"), ""},
      {"AU05", "Upper Lid Raiser", Pair("eyeWide"), ""},
      {"AU06", "Cheek Raiser", Pair("cheekSquint"), ""},
      {"AU07", "Lid Tightener", Pair("eyeSquint"), ""},
      {"AU09", "Nose Wrinkler", Pair("noseSneer"), ""},
      {"AU10", "Upper Lip Raiser", Pair("mouthUpperUp"), ""},
      {"AU12", "Lip Corner Puller", Pair("mouthSmile"), ""},
      {"AU13", "Cheek Puffer", Pair("cheekPuff"), "FACS 1978 numbering"},
      {"AU14", "Dimpler", Pair("mouthDimple"), ""},
      {"AU15", "Lip Corner Depressor", Pair("mouthFrown"), ""},
      {"AU16", "Lower Lip Depressor", Pair("mouthLowerDown"), ""},
      {"AU17", "Chin Raiser", {{"mouthShrugLower", 1.0}}, ""},
      {"AU18", "Lip Pucker", {{"mouthPucker", 1.0}}, ""},
      {"AU20", "Lip Stretcher", Pair("mouthStretch"), ""},
      {"AU22", "Lip Funneler", {{"mouthFunnel", 1.0}}, ""},
      {"AU23", "Lip Tightener",
       Join(Pair("mouthPress", 0.5), {{"mouthRollUpper", 0.25}, {"mouthRollLower", 0.25}}),
       "no single ICT shape: lips pressed and narrowed (half a press, a quarter of each roll)"},
      {"AU24", "Lip Pressor", Pair("mouthPress"), ""},
      {"AU25", "Lips Part",
       Join(Join(Pair("mouthLowerDown", 0.6), Pair("mouthUpperUp", 0.3)), {{"jawOpen", 0.08}}),
       "no single ICT shape: lower lip down, upper lip up a little, the jaw barely open"},
      {"AU26", "Jaw Drop", {{"jawOpen", 0.4}}, "jawOpen at 0.4: a relaxed jaw drop"},
      {"AU27", "Mouth Stretch", {{"jawOpen", 1.0}}, ""},
      {"AU28", "Lip Suck", {{"mouthRollLower", 1.0}, {"mouthRollUpper", 1.0}}, ""},
      {"AU29", "Jaw Thrust", {{"jawForward", 1.0}}, ""},
      {"AU45", "Blink", Pair("eyeBlink"), ""},
  };
}

// The terms of `side` ('L' or 'R') when every term is sided; empty otherwise.
std::vector<ShapeTerm> SideTerms(const std::vector<ShapeTerm>& terms, char side) {
  std::vector<ShapeTerm> out;
  for (const auto& t : terms) {
    const size_t n = t.shape.size();
    if (n < 2 || t.shape[n - 2] != '_') return {};
    if (t.shape[n - 1] == side) out.push_back(t);
  }
  return out;
}

std::vector<FacsEntry> MakeTable() {
  std::vector<FacsEntry> table;
  for (const Row& r : Rows()) {
    table.push_back({r.label, r.name, r.terms, r.note});
    for (char side : {'L', 'R'}) {
      auto terms = SideTerms(r.terms, side);
      if (!terms.empty())
        table.push_back({std::string(r.label) + side, r.name, std::move(terms), r.note});
    }
  }
  std::sort(table.begin(), table.end(),
            [](const FacsEntry& a, const FacsEntry& b) { return a.label < b.label; });
  return table;
}

}  // namespace

const std::vector<FacsEntry>& FacsTable() {
  static const std::vector<FacsEntry> table = MakeTable();
  return table;
}

const std::vector<FacsEntry>& MocapOnlyActions() {
  static const std::vector<FacsEntry> actions = {
      {"AU11", "Nasolabial Deepener", Join({{"mouthShrugUpper", 0.5}}, Pair("mouthUpperUp", 0.25)),
       "mocap only: the upper lip and the nasolabial furrow raised"},
      {"AU38", "Nostril Dilator", Pair("noseSneer", 0.35), "mocap only: the alae lifted"},
      {"AU41", "Lid Droop", Join(Pair("eyeBlink", 0.3), Pair("browDown", 0.15)),
       "mocap only: the upper lids a third closed, the brows relaxed down a little"},
  };
  return actions;
}

const FacsEntry* FindFacsEntry(const std::string& label) {
  for (const auto* table : {&FacsTable(), &MocapOnlyActions()})
    for (const auto& e : *table)
      if (e.label == label) return &e;
  return nullptr;
}

std::string IctShapeName(const std::string& name) {
  const auto& ict = model::FaceXModelExpressionNames();
  if (std::find(ict.begin(), ict.end(), name) != ict.end()) return name;
  for (const char* side : {"Left", "Right"}) {
    const std::string s(side);
    if (name.size() > s.size() && name.compare(name.size() - s.size(), s.size(), s) == 0) {
      const std::string stem = name.substr(0, name.size() - s.size()) + "_" + s[0];
      if (std::find(ict.begin(), ict.end(), stem) != ict.end()) return stem;
    }
  }
  // ARKit's "cheekSquint" and "browInnerUp" exist per side in ICT only; a bare name of a
  // sided ICT shape is not a shape of its own.
  return "";
}

}  // namespace facestudy::actors
