#include "stimuli/actors/face_model_input.h"

#include <algorithm>
#include <map>
#include <set>

#include "facestudy/common/input_error.h"
#include "stimuli/actors/facs_table.h"
#include "stimuli/model/facexmodel_convert.h"
#include "stimuli/model/gltf_import.h"

namespace facestudy::actors {

namespace {

// "Face.jawOpen" -> "jawOpen".
std::string WithoutPrefix(const std::string& name) {
  const size_t cut = name.find_last_of(".:");
  return cut == std::string::npos ? name : name.substr(cut + 1);
}

// An ARKit bilateral name whose ICT shape exists only per side ("cheekPuff"), or "".
std::string BareStem(const std::string& name) {
  const auto& ict = model::FaceXModelExpressionNames();
  const auto has = [&](const std::string& s) {
    return std::find(ict.begin(), ict.end(), s) != ict.end();
  };
  return has(name + "_L") && has(name + "_R") ? name : "";
}

// "a, b, c and 4 more".
std::string ListOf(const std::vector<std::string>& names) {
  std::string s;
  const size_t shown = std::min<size_t>(names.size(), 12);
  for (size_t i = 0; i < shown; ++i) s += (i ? ", " : "") + names[i];
  if (names.size() > shown) s += " and " + std::to_string(names.size() - shown) + " more";
  return s;
}

// The delta of `e` from ICT-named shapes (and bare ARKit stems), or false when a shape
// is missing.
bool BuildEntry(const FacsEntry& e, const std::map<std::string, size_t>& ict,
                const std::map<std::string, size_t>& bare,
                const std::vector<Eigen::Matrix3Xd>& deltas, Eigen::Matrix3Xd* out,
                std::set<size_t>* used) {
  Eigen::Matrix3Xd sum = Eigen::Matrix3Xd::Zero(3, deltas.front().cols());
  std::set<std::string> stems_done;
  std::vector<size_t> parts;
  for (const ShapeTerm& t : e.terms) {
    if (const auto it = ict.find(t.shape); it != ict.end()) {
      sum += t.weight * deltas[it->second];
      parts.push_back(it->second);
      continue;
    }
    // x_L missing: a bare x stands for the pair when the entry has both sides alike.
    const size_t n = t.shape.size();
    if (n < 3 || t.shape[n - 2] != '_') return false;
    const std::string stem = t.shape.substr(0, n - 2);
    const std::string other = stem + (t.shape[n - 1] == 'L' ? "_R" : "_L");
    const auto b = bare.find(stem);
    const bool paired = std::any_of(e.terms.begin(), e.terms.end(), [&](const ShapeTerm& o) {
      return o.shape == other && o.weight == t.weight;
    });
    if (b == bare.end() || !paired || ict.count(other)) return false;
    if (stems_done.insert(stem).second) {
      sum += t.weight * deltas[b->second];
      parts.push_back(b->second);
    }
  }
  *out = sum;
  used->insert(parts.begin(), parts.end());
  return true;
}

}  // namespace

model::BlendshapeModel AuModelFromNamedShapes(const model::TriangleMesh& neutral,
                                              const std::vector<std::string>& names,
                                              const std::vector<Eigen::Matrix3Xd>& deltas,
                                              const std::string& source) {
  std::map<std::string, size_t> by_label, ict, bare;
  std::vector<std::string> unmapped;
  for (size_t i = 0; i < names.size(); ++i) {
    const std::string name = WithoutPrefix(names[i]);
    if (const std::string label = model::CanonicalAuLabel(name); !label.empty()) {
      if (by_label.count(label))
        throw InputError(source, 0,
                         "two morph targets are " + label + ": \"" + names[by_label[label]] +
                             "\" and \"" + names[i] + "\"");
      by_label[label] = i;
    } else if (const std::string s = IctShapeName(name); !s.empty()) {
      ict[s] = i;
    } else if (const std::string stem = BareStem(name); !stem.empty()) {
      bare[stem] = i;
    } else if (model::CanonicalLookLabel(name).empty()) {  // look shapes: below
      unmapped.push_back(names[i].empty() ? "(unnamed)" : names[i]);
    }
  }
  std::map<std::string, Eigen::Matrix3Xd> shapes;
  for (const auto& [label, i] : by_label) shapes[label] = deltas[i];
  std::set<size_t> used;
  if (!ict.empty() || !bare.empty())
    for (const FacsEntry& e : FacsTable()) {
      Eigen::Matrix3Xd d;
      if (!shapes.count(e.label) && BuildEntry(e, ict, bare, deltas, &d, &used))
        shapes[e.label] = d;
    }
  if (shapes.empty())
    throw InputError(source, 0,
                     "no morph target maps to an AU (by AU label, ARKit or ICT name; the "
                     "FACS table in docs/stimuli.md): " +
                         (unmapped.empty() ? std::string("no targets") : ListOf(unmapped)));
  // The lids' look shapes, which no AU uses: kept beside the AUs (mesh.h).
  std::map<std::string, size_t> looks;
  for (size_t i = 0; i < names.size(); ++i)
    if (const std::string l = model::CanonicalLookLabel(WithoutPrefix(names[i])); !l.empty()) {
      if (looks.count(l))
        throw InputError(source, 0,
                         "two morph targets are " + l + ": \"" + names[looks[l]] + "\" and \"" +
                             names[i] + "\"");
      looks[l] = i;
      used.insert(i);
    }
  std::vector<std::string> unused;
  for (const auto* m : {&ict, &bare})
    for (const auto& [name, i] : *m)
      if (!used.count(i)) unused.push_back(names[i]);
  model::BlendshapeModel m;
  if (!unmapped.empty())
    m.warnings.push_back(source +
                         ": morph targets that map to no AU, left out: " + ListOf(unmapped));
  if (!unused.empty())
    m.warnings.push_back(source +
                         ": shapes no AU of the FACS table uses, left out: " + ListOf(unused));
  m.neutral = neutral;
  for (auto& [label, d] : shapes) {  // std::map: sorted by label
    m.labels.push_back(label);
    m.deltas.push_back(std::move(d));
  }
  for (const auto& [label, i] : looks) {
    m.look_labels.push_back(label);
    m.look_deltas.push_back(deltas[i]);
  }
  return m;
}

model::BlendshapeModel ReadFaceModel(const std::filesystem::path& path,
                                     model::LengthUnit obj_units) {
  if (!model::IsGltfPath(path)) {
    model::BlendshapeModel m = model::ReadObjFolder(path);
    model::ToMillimetres(m, obj_units, path.string());
    return m;
  }
  model::GltfMorphMesh g = model::ReadGltfMorphMesh(path);
  model::BlendshapeModel m =
      AuModelFromNamedShapes(g.neutral, g.target_names, g.deltas, path.string());
  m.warnings.insert(m.warnings.begin(), g.warnings.begin(), g.warnings.end());
  if (!g.texture_png.empty()) {
    m.texture = path.string() + ": base colour image";
    m.texture_png = std::move(g.texture_png);
  }
  model::ToMillimetres(m, model::LengthUnit::kM, path.string(), false);
  return m;
}

std::vector<std::string> FaceModelLabels(const std::filesystem::path& path) {
  if (!model::IsGltfPath(path)) return model::ObjFolderLabels(path);
  return ReadFaceModel(path, model::LengthUnit::kM).labels;
}

}  // namespace facestudy::actors
