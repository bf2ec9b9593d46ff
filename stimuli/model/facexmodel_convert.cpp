#include "stimuli/model/facexmodel_convert.h"

#include <charconv>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>

#include "facestudy/common/input_error.h"
#include "facestudy/common/option_field.h"

namespace facestudy::model {

namespace fs = std::filesystem;

namespace {

constexpr int kIctVertices = 26719;
constexpr float kCmToMm = 10.0f;
constexpr float kSparseThresholdMm = 0.001f;

// A kept part: ICT README's vertex and polygon index ranges (inclusive).
struct IctPart {
  const char* name;
  int first_vertex, last_vertex, first_polygon, last_polygon;
};
constexpr IctPart kParts[] = {
    {"face", 0, 9408, 0, 9229},
    {"head_neck", 9409, 11247, 9230, 11143},
    {"mouth_socket", 11248, 13293, 11144, 13225},
    {"eye_socket_left", 13294, 13677, 13226, 13629},
    {"eye_socket_right", 13678, 14061, 13630, 14033},
    {"gums_tongue", 14062, 17038, 14034, 17005},
    // The teeth in six runs, front teeth and molar groups apart (ICT's README, "Teeth
    // Details"). Leaving the molars out of drawing was tried and refused: with the jaw
    // open (AU25-27) they show in a few pixels.
    {"teeth_molars_upper_left", 17039, 17606, 17006, 17592},
    {"teeth_front_upper", 17607, 18678, 17593, 18662},
    {"teeth_molars_upper_right", 18679, 19246, 18663, 19249},
    {"teeth_molars_lower_left", 19247, 19813, 19250, 19831},
    {"teeth_front_lower", 19814, 20883, 19832, 20913},
    {"teeth_molars_lower_right", 20884, 21450, 20914, 21495},
    {"eyeball_sclera_left", 21451, 22220, 21496, 22295},
    {"eyeball_iris_left", 22221, 23020, 22296, 23093},
    {"eyeball_sclera_right", 23021, 23790, 23094, 23893},
    {"eyeball_iris_right", 23791, 24590, 23894, 24691},
    {"eyelashes_left", 25351, 26034, 25304, 25843},
    {"eyelashes_right", 26035, 26718, 25844, 26383},
};

// ICT README, "Multi-PIE 68 point facial landmarks indices".
constexpr int kLandmarks[68] = {
    1225, 1888, 1052, 367,  1719, 1722, 2199, 1447, 966,  3661, 4390, 3927, 3924, 2608,
    3272, 4088, 3443, 268,  493,  1914, 2044, 1401, 3615, 4240, 4114, 2734, 2509, 978,
    4527, 4942, 4857, 1140, 2075, 1147, 4269, 3360, 1507, 1542, 1537, 1528, 1518, 1511,
    3742, 3751, 3756, 3721, 3725, 3732, 5708, 5695, 2081, 0,    4275, 6200, 6213, 6346,
    6461, 5518, 5957, 5841, 5702, 5711, 5533, 6216, 6207, 6470, 5517, 5966};

std::string ReadText(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  if (!in) throw InputError(p.string(), 0, "is missing from the FaceXModel folder");
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

struct ObjLines {
  std::vector<float> v;                             // 3 per vertex, cm
  std::vector<float> vt;                            // 2 per uv
  std::vector<std::vector<std::pair<int, int>>> f;  // per polygon (vertex, uv), 0-based
};

float Number(const char*& p, const char* end, const fs::path& file, int line) {
  while (p < end && (*p == ' ' || *p == '\t')) ++p;
  float x = 0;
  const auto r = std::from_chars(p, end, x);
  if (r.ec != std::errc()) throw InputError(file.string(), line, "bad number");
  p = r.ptr;
  return x;
}

int Index(const char*& p, const char* end, const fs::path& file, int line) {
  int x = 0;
  const auto r = std::from_chars(p, end, x);
  if (r.ec != std::errc() || x < 1) throw InputError(file.string(), line, "bad face index");
  p = r.ptr;
  return x - 1;
}

// The v, vt and (when `faces`) f lines of an ICT OBJ.
ObjLines ParseIctObj(const fs::path& file, bool faces) {
  const std::string text = ReadText(file);
  ObjLines o;
  int line = 0;
  for (size_t pos = 0; pos < text.size();) {
    size_t eol = text.find('\n', pos);
    if (eol == std::string::npos) eol = text.size();
    ++line;
    const char* p = text.data() + pos;
    const char* end = text.data() + eol;
    pos = eol + 1;
    if (end - p > 2 && p[0] == 'v' && p[1] == ' ') {
      p += 2;
      for (int k = 0; k < 3; ++k) o.v.push_back(Number(p, end, file, line));
    } else if (faces && end - p > 3 && p[0] == 'v' && p[1] == 't' && p[2] == ' ') {
      p += 3;
      for (int k = 0; k < 2; ++k) o.vt.push_back(Number(p, end, file, line));
    } else if (faces && end - p > 2 && p[0] == 'f' && p[1] == ' ') {
      p += 2;
      std::vector<std::pair<int, int>> poly;
      while (p < end) {
        while (p < end && *p == ' ') ++p;
        if (p >= end || *p == '\r') break;
        const int v = Index(p, end, file, line);
        if (p >= end || *p != '/') throw InputError(file.string(), line, "face without uv index");
        ++p;
        poly.emplace_back(v, Index(p, end, file, line));
        while (p < end && *p != ' ') ++p;  // a normal index, if any
      }
      if (poly.size() < 3) throw InputError(file.string(), line, "face with fewer than 3 corners");
      o.f.push_back(std::move(poly));
    }
  }
  if (o.v.size() != 3u * kIctVertices)
    throw InputError(file.string(), 0,
                     "has " + std::to_string(o.v.size() / 3) + " vertices, not ICT's " +
                         std::to_string(kIctVertices));
  return o;
}

// Old vertex index -> kept index, or -1.
std::vector<int> KeptVertices() {
  std::vector<int> map(kIctVertices, -1);
  int next = 0;
  for (const IctPart& p : kParts)
    for (int v = p.first_vertex; v <= p.last_vertex; ++v) map[static_cast<size_t>(v)] = next++;
  return map;
}

void BuildTopology(const ObjLines& obj, const fs::path& file, const std::vector<int>& keep,
                   FaceAsset& a) {
  std::map<int, int> uv_map;
  std::vector<int> uv_order;
  std::vector<Eigen::Vector3i> tri, tri_uv;
  for (const IctPart& part : kParts) {
    FacePart fp{part.name, static_cast<int>(tri.size()), 0};
    if (part.last_polygon >= static_cast<int>(obj.f.size()))
      throw InputError(file.string(), 0, "has fewer polygons than ICT's topology");
    for (int q = part.first_polygon; q <= part.last_polygon; ++q) {
      const auto& poly = obj.f[static_cast<size_t>(q)];
      std::vector<int> vi, ui;
      for (const auto& [v, t] : poly) {
        if (v >= kIctVertices || keep[static_cast<size_t>(v)] < 0 ||
            t >= static_cast<int>(obj.vt.size() / 2))
          throw InputError(file.string(), 0, "polygon " + std::to_string(q) + " leaves its part");
        vi.push_back(keep[static_cast<size_t>(v)]);
        auto [it, fresh] = uv_map.emplace(t, static_cast<int>(uv_order.size()));
        if (fresh) uv_order.push_back(t);
        ui.push_back(it->second);
      }
      for (size_t k = 1; k + 1 < vi.size(); ++k) {
        tri.emplace_back(vi[0], vi[k], vi[k + 1]);
        tri_uv.emplace_back(ui[0], ui[k], ui[k + 1]);
      }
    }
    fp.face_count = static_cast<int>(tri.size()) - fp.first_face;
    a.parts.push_back(fp);
  }
  a.faces.resize(3, static_cast<Eigen::Index>(tri.size()));
  a.face_uvs.resize(3, static_cast<Eigen::Index>(tri.size()));
  for (size_t i = 0; i < tri.size(); ++i) {
    a.faces.col(static_cast<Eigen::Index>(i)) = tri[i];
    a.face_uvs.col(static_cast<Eigen::Index>(i)) = tri_uv[i];
  }
  a.uvs.resize(2, static_cast<Eigen::Index>(uv_order.size()));
  for (size_t i = 0; i < uv_order.size(); ++i)
    for (int c = 0; c < 2; ++c)
      a.uvs(c, static_cast<Eigen::Index>(i)) = obj.vt[2 * static_cast<size_t>(uv_order[i]) + c];
}

Eigen::Matrix3Xf KeptPositions(const ObjLines& obj, const std::vector<int>& keep, int kept) {
  Eigen::Matrix3Xf p(3, kept);
  for (int v = 0; v < kIctVertices; ++v)
    if (keep[static_cast<size_t>(v)] >= 0)
      for (int c = 0; c < 3; ++c)
        p(c, keep[static_cast<size_t>(v)]) = kCmToMm * obj.v[3 * static_cast<size_t>(v) + c];
  return p;
}

SparseDelta Delta(const std::string& name, const Eigen::Matrix3Xf& shape,
                  const Eigen::Matrix3Xf& neutral) {
  SparseDelta d;
  d.name = name;
  const Eigen::Matrix3Xf diff = shape - neutral;
  for (Eigen::Index i = 0; i < diff.cols(); ++i)
    if (diff.col(i).cwiseAbs().maxCoeff() > kSparseThresholdMm)
      d.vertices.push_back(static_cast<int>(i));
  d.displacement.resize(3, static_cast<Eigen::Index>(d.vertices.size()));
  for (size_t k = 0; k < d.vertices.size(); ++k)
    d.displacement.col(static_cast<Eigen::Index>(k)) = diff.col(d.vertices[k]);
  return d;
}

}  // namespace

const std::vector<std::string>& FaceXModelExpressionNames() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n;
    for (const char* s :
         {"browDown", "browInnerUp", "browOuterUp", "cheekPuff", "cheekSquint", "eyeBlink",
          "eyeLookDown", "eyeLookIn", "eyeLookOut", "eyeLookUp", "eyeSquint", "eyeWide"}) {
      n.push_back(std::string(s) + "_L");
      n.push_back(std::string(s) + "_R");
    }
    for (const char* s : {"jawForward", "jawLeft", "jawOpen", "jawRight", "mouthClose"})
      n.emplace_back(s);
    for (const char* s : {"mouthDimple", "mouthFrown"}) {
      n.push_back(std::string(s) + "_L");
      n.push_back(std::string(s) + "_R");
    }
    n.emplace_back("mouthFunnel");
    n.emplace_back("mouthLeft");
    for (const char* s : {"mouthLowerDown", "mouthPress"}) {
      n.push_back(std::string(s) + "_L");
      n.push_back(std::string(s) + "_R");
    }
    for (const char* s : {"mouthPucker", "mouthRight", "mouthRollLower", "mouthRollUpper",
                          "mouthShrugLower", "mouthShrugUpper"})
      n.emplace_back(s);
    for (const char* s : {"mouthSmile", "mouthStretch", "mouthUpperUp", "noseSneer"}) {
      n.push_back(std::string(s) + "_L");
      n.push_back(std::string(s) + "_R");
    }
    return n;
  }();
  return names;
}

FaceAsset ConvertFaceXModel(const fs::path& dir, const FaceXModelOptions& options) {
  if (!fs::is_directory(dir)) throw InputError(dir.string(), 0, "is not a folder");
  if (options.identities < 0 || options.identities > 100)
    throw InputError(OptionField("identities"), 0, "must be 0 to 100 (FaceXModel has 100)");
  const std::vector<int> keep = KeptVertices();
  int kept = 0;
  for (int k : keep) kept += k >= 0;
  FaceAsset a;
  const fs::path neutral_file = dir / "generic_neutral_mesh.obj";
  const ObjLines neutral = ParseIctObj(neutral_file, true);
  BuildTopology(neutral, neutral_file, keep, a);
  a.neutral = KeptPositions(neutral, keep, kept);
  a.landmarks.assign(std::begin(kLandmarks), std::end(kLandmarks));
  for (const std::string& name : FaceXModelExpressionNames())
    a.shapes.push_back(Delta(
        name, KeptPositions(ParseIctObj(dir / (name + ".obj"), false), keep, kept), a.neutral));
  for (int i = 0; i < options.identities; ++i) {
    char name[32];
    std::snprintf(name, sizeof name, "identity%03d", i);
    a.identities.push_back(Delta(
        name, KeptPositions(ParseIctObj(dir / (std::string(name) + ".obj"), false), keep, kept),
        a.neutral));
  }
  return a;
}

}  // namespace facestudy::model
