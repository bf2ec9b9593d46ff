#include "stimuli/model/obj.h"

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>

#include "facestudy/common/ascii.h"
#include "facestudy/common/atomic_output.h"
#include "facestudy/common/input_error.h"
#include "facestudy/common/option_field.h"
#include "facestudy/common/text_fields.h"

namespace facestudy::model {

namespace {

std::vector<std::string_view> Words(std::string_view line) {
  std::vector<std::string_view> w;
  size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && (line[i] == ' ' || line[i] == '\t' || line[i] == '\r')) ++i;
    size_t j = i;
    while (j < line.size() && line[j] != ' ' && line[j] != '\t' && line[j] != '\r') ++j;
    if (j > i) w.push_back(line.substr(i, j - i));
    i = j;
  }
  return w;
}

// Resolves a 1-based (or negative, relative) OBJ index into 0-based.
int ResolveIndex(std::string_view text, int count, const std::string& name, int line,
                 const char* what) {
  const long i = static_cast<long>(
      ParseInteger(text, name, line, std::string(what) + " index", -(1LL << 31), 1LL << 31));
  const long r = i > 0 ? i - 1 : count + i;
  if (i == 0 || r < 0 || r >= count)
    throw InputError(name, line,
                     std::string(what) + " index " + std::to_string(i) + " out of range (" +
                         std::to_string(count) + " defined)");
  return static_cast<int>(r);
}

}  // namespace

TriangleMesh ParseObj(const std::string& text, const std::string& name) {
  std::vector<Eigen::Vector3d> v;
  std::vector<Eigen::Vector2d> vt;
  std::vector<Eigen::Vector3i> f, fuv;
  bool any_uv = false, all_uv = true;
  std::vector<std::string> part_names;
  std::vector<int> face_parts;
  int part = -1;
  const auto lines = SplitLines(text);
  for (size_t li = 0; li < lines.size(); ++li) {
    const int ln = static_cast<int>(li) + 1;
    const auto w = Words(lines[li]);
    if (w.empty() || w[0][0] == '#') continue;
    if (w[0] == "v") {
      if (w.size() < 4) throw InputError(name, ln, "vertex needs three coordinates");
      v.emplace_back(ParseNumber(w[1], name, ln, "x"), ParseNumber(w[2], name, ln, "y"),
                     ParseNumber(w[3], name, ln, "z"));
    } else if (w[0] == "vt") {
      if (w.size() < 3) throw InputError(name, ln, "texture coordinate needs u and v");
      vt.emplace_back(ParseNumber(w[1], name, ln, "u"), ParseNumber(w[2], name, ln, "v"));
    } else if (w[0] == "g" || w[0] == "o") {
      const std::string g = w.size() > 1 ? std::string(w[1]) : "default";
      const auto it = std::find(part_names.begin(), part_names.end(), g);
      part = static_cast<int>(it - part_names.begin());
      if (it == part_names.end()) part_names.push_back(g);
    } else if (w[0] == "f") {
      if (w.size() < 4) throw InputError(name, ln, "face needs at least three vertices");
      std::vector<int> pv, pt;
      for (size_t k = 1; k < w.size(); ++k) {
        const auto parts = SplitFields(w[k], '/');
        pv.push_back(ResolveIndex(parts[0], static_cast<int>(v.size()), name, ln, "vertex"));
        if (parts.size() > 1 && !parts[1].empty()) {
          pt.push_back(ResolveIndex(parts[1], static_cast<int>(vt.size()), name, ln, "texture"));
        }
      }
      const bool has_uv = pt.size() == pv.size();
      any_uv |= has_uv;
      all_uv &= has_uv;
      for (size_t k = 1; k + 1 < pv.size(); ++k) {
        f.emplace_back(pv[0], pv[k], pv[k + 1]);
        face_parts.push_back(part);
        if (has_uv) fuv.emplace_back(pt[0], pt[k], pt[k + 1]);
      }
    }
  }
  if (v.empty()) throw InputError(name, 0, "no vertices");
  if (f.empty()) throw InputError(name, 0, "no faces");
  TriangleMesh m;
  m.vertices.resize(3, static_cast<Eigen::Index>(v.size()));
  for (size_t i = 0; i < v.size(); ++i) m.vertices.col(static_cast<Eigen::Index>(i)) = v[i];
  m.faces.resize(3, static_cast<Eigen::Index>(f.size()));
  for (size_t i = 0; i < f.size(); ++i) m.faces.col(static_cast<Eigen::Index>(i)) = f[i];
  if (!part_names.empty()) {
    // Faces before the first group belong to a part of their own.
    if (std::count(face_parts.begin(), face_parts.end(), -1) > 0) {
      part_names.push_back("default");
      for (int& fp : face_parts)
        if (fp < 0) fp = static_cast<int>(part_names.size()) - 1;
    }
    m.part_names = std::move(part_names);
    m.face_parts = std::move(face_parts);
  }
  if (any_uv && all_uv) {
    m.uvs.resize(2, static_cast<Eigen::Index>(vt.size()));
    for (size_t i = 0; i < vt.size(); ++i) m.uvs.col(static_cast<Eigen::Index>(i)) = vt[i];
    m.face_uvs.resize(3, static_cast<Eigen::Index>(fuv.size()));
    for (size_t i = 0; i < fuv.size(); ++i) m.face_uvs.col(static_cast<Eigen::Index>(i)) = fuv[i];
  }
  return m;
}

TriangleMesh ReadObj(const std::filesystem::path& path) {
  return ParseObj(ReadWholeFile(path.string()), path.string());
}

std::string SerializeObj(const TriangleMesh& mesh, const std::string& mtl) {
  std::string o;
  o.reserve(static_cast<size_t>(mesh.vertex_count()) * 40 +
            static_cast<size_t>(mesh.face_count()) * 30);
  o += "# facestudy OBJ, millimetres\n";
  if (!mtl.empty()) o += "mtllib " + mtl + "\nusemtl skin\n";
  char buf[128];
  for (int i = 0; i < mesh.vertex_count(); ++i) {
    std::snprintf(buf, sizeof buf, "v %.5f %.5f %.5f\n", mesh.vertices(0, i), mesh.vertices(1, i),
                  mesh.vertices(2, i));
    o += buf;
  }
  for (Eigen::Index i = 0; i < mesh.uvs.cols(); ++i) {
    std::snprintf(buf, sizeof buf, "vt %.6f %.6f\n", mesh.uvs(0, i), mesh.uvs(1, i));
    o += buf;
  }
  const bool uv = mesh.face_uvs.cols() == mesh.faces.cols() && mesh.uvs.cols() > 0;
  const bool parts = mesh.face_parts.size() == static_cast<size_t>(mesh.face_count());
  for (int i = 0; i < mesh.face_count(); ++i) {
    if (parts && (i == 0 || mesh.face_parts[i] != mesh.face_parts[i - 1]))
      o += "g " + mesh.part_names[static_cast<size_t>(mesh.face_parts[i])] + "\n";
    if (uv) {
      std::snprintf(buf, sizeof buf, "f %d/%d %d/%d %d/%d\n", mesh.faces(0, i) + 1,
                    mesh.face_uvs(0, i) + 1, mesh.faces(1, i) + 1, mesh.face_uvs(1, i) + 1,
                    mesh.faces(2, i) + 1, mesh.face_uvs(2, i) + 1);
    } else {
      std::snprintf(buf, sizeof buf, "f %d %d %d\n", mesh.faces(0, i) + 1, mesh.faces(1, i) + 1,
                    mesh.faces(2, i) + 1);
    }
    o += buf;
  }
  return o;
}

namespace {

// The delta (3 x V) of shape file `path` against `n`; InputError for another topology.
Eigen::Matrix3Xd ShapeDelta(const std::filesystem::path& path, const TriangleMesh& n) {
  const TriangleMesh s = ReadObj(path);
  if (s.vertex_count() != n.vertex_count())
    throw InputError(path.string(), 0,
                     std::to_string(s.vertex_count()) + " vertices, but neutral.obj has " +
                         std::to_string(n.vertex_count()));
  if (s.face_count() != n.face_count())
    throw InputError(path.string(), 0,
                     std::to_string(s.face_count()) + " triangles, but neutral.obj has " +
                         std::to_string(n.face_count()));
  for (int fi = 0; fi < n.face_count(); ++fi)
    if (s.faces.col(fi) != n.faces.col(fi))
      throw InputError(
          path.string(), 0,
          "triangle " + std::to_string(fi + 1) + " connects other vertices than in neutral.obj");
  return s.vertices - n.vertices;
}

}  // namespace

BlendshapeModel ReadObjFolder(const std::filesystem::path& folder) {
  namespace fs = std::filesystem;
  if (!fs::is_directory(folder)) throw InputError(folder.string(), 0, "is not a folder");
  const fs::path neutral_path = folder / "neutral.obj";
  if (!fs::exists(neutral_path)) throw InputError(folder.string(), 0, "has no neutral.obj");
  BlendshapeModel model;
  model.neutral = ReadObj(neutral_path);
  if (model.neutral.face_count() == 0)
    throw InputError(neutral_path.string(), 0, "has no triangles");
  std::map<std::string, fs::path> shapes, looks;
  std::vector<fs::path> entries;
  for (const auto& e : fs::directory_iterator(folder)) entries.push_back(e.path());
  std::sort(entries.begin(), entries.end());
  for (const auto& p : entries) {
    const std::string ext = LowerExtension(p);
    if (ext == ".png" && p.stem() == "texture") model.texture = p;
    if (ext != ".obj" || p.filename() == "neutral.obj") continue;
    const std::string label = CanonicalAuLabel(p.stem().string());
    const std::string look = CanonicalLookLabel(p.stem().string());
    if (label.empty() && look.empty()) {
      model.warnings.push_back(p.string() +
                               ": not named as an AU label (AU01.obj, AU12L.obj) or a look "
                               "shape (eyeLookDown_L.obj); skipped");
      continue;
    }
    auto& into = label.empty() ? looks : shapes;
    const std::string& key = label.empty() ? look : label;
    if (into.count(key))
      throw InputError(p.string(), 0,
                       "a second file for " + key + " (also " + into[key].string() + ")");
    into[key] = p;
  }
  if (shapes.empty())
    throw InputError(folder.string(), 0,
                     "no AU shape files (AU01.obj, AU12L.obj, ...) beside neutral.obj");
  for (const auto& [label, path] : shapes) {
    model.labels.push_back(label);
    model.deltas.push_back(ShapeDelta(path, model.neutral));
  }
  // Look shapes are optional: one of another topology is skipped with a warning.
  for (const auto& [label, path] : looks) {
    try {
      Eigen::Matrix3Xd delta = ShapeDelta(path, model.neutral);
      model.look_labels.push_back(label);
      model.look_deltas.push_back(std::move(delta));
    } catch (const InputError& e) {
      model.warnings.push_back(std::string(e.what()) + "; the look shape is skipped");
    }
  }
  if (!model.texture.empty()) {
    std::ifstream in(model.texture, std::ios::binary);
    if (!in) throw InputError(model.texture.string(), 0, "cannot be read");
    model.texture_png.assign(std::istreambuf_iterator<char>(in), {});
  }
  return model;
}

void WriteObjFolder(const BlendshapeModel& model, const std::filesystem::path& folder,
                    const std::string& texture_png) {
  const bool tex = !texture_png.empty();
  if (tex) {
    WriteFileAtomically(folder / "texture.png", texture_png);
    WriteFileAtomically(folder / "neutral.mtl",
                        "newmtl skin\nKa 1 1 1\nKd 1 1 1\nKs 0.1 0.1 0.1\nNs 20\nmap_Kd "
                        "texture.png\nmap_d -imfchan m texture.png\n");
  }
  WriteFileAtomically(folder / "neutral.obj",
                      SerializeObj(model.neutral, tex ? "neutral.mtl" : ""));
  // A shape file repeats the positions and triangles; its UVs are neutral.obj's (a shape
  // file without vt lines keeps each file of a 26,000-vertex head under 2 MB).
  auto write_shape = [&](const std::string& label, const Eigen::Matrix3Xd& delta) {
    TriangleMesh s = model.neutral;
    s.vertices += delta;
    s.uvs.resize(2, 0);
    s.face_uvs.resize(3, 0);
    WriteFileAtomically(folder / (label + ".obj"), SerializeObj(s, tex ? "neutral.mtl" : ""));
  };
  for (int i = 0; i < model.shape_count(); ++i) write_shape(model.labels[i], model.deltas[i]);
  for (size_t i = 0; i < model.look_labels.size(); ++i)
    write_shape(model.look_labels[i], model.look_deltas[i]);
}

void ToMillimetres(BlendshapeModel& model, LengthUnit unit, const std::string& source,
                   bool unit_is_option) {
  const double k = MillimetresPer(unit);
  model.neutral.vertices *= k;
  for (auto& d : model.deltas) d *= k;
  for (auto& d : model.look_deltas) d *= k;
  const Eigen::Matrix3Xd& v = model.neutral.vertices;
  if (v.cols() < 3 || model.neutral.face_count() == 0)
    throw InputError(source, 0, "the face has no triangles");
  const double width = v.row(0).maxCoeff() - v.row(0).minCoeff();
  constexpr double kMinMm = 80, kMaxMm = 400;
  if (width >= kMinMm && width <= kMaxMm) return;
  std::string hint;
  for (LengthUnit u : {LengthUnit::kMm, LengthUnit::kCm, LengthUnit::kM}) {
    const double w = width / k * MillimetresPer(u);
    if (w >= kMinMm && w <= kMaxMm)
      hint = (unit_is_option ? "; with " + OptionField("model_units") + " " : "; read as ") +
             std::string(LengthUnitName(u)) + " it would be " +
             std::to_string(static_cast<int>(w)) + " mm" +
             (unit_is_option ? "" : ": export it in metres");
  }
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.1f", width);
  const std::string in_unit =
      unit_is_option
          ? " mm wide in " + OptionField("model_units") + " " + LengthUnitName(unit)
          : std::string(" mm wide in ") + LengthUnitName(unit) +
                " (the unit of the format)";
  throw InputError(
      source, 0,
      std::string("the face is ") + buf + in_unit + ", not a head's 80 to 400 mm" + hint);
}

std::vector<std::string> ObjFolderLabels(const std::filesystem::path& dir) {
  if (!std::filesystem::is_directory(dir)) throw InputError(dir.string(), 0, "is not a folder");
  std::vector<std::string> labels;
  for (const auto& e : std::filesystem::directory_iterator(dir))
    if (e.path().extension() == ".obj") {
      const std::string l = CanonicalAuLabel(e.path().stem().string());
      if (!l.empty()) labels.push_back(l);
    }
  std::sort(labels.begin(), labels.end());
  return labels;
}

}  // namespace facestudy::model
