#include "stimuli/model/face_asset.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>

#include "facestudy/common/input_error.h"

namespace facestudy::model {

namespace {

constexpr char kMagic[8] = {'F', 'S', 'F', 'A', 'C', 'E', '0', '1'};
constexpr uint32_t kVersion = 1;

class Writer {
 public:
  void U32(uint32_t v) {
    for (int i = 0; i < 4; ++i) bytes_.push_back(static_cast<char>((v >> (8 * i)) & 0xff));
  }
  void I16(int16_t v) {
    const auto u = static_cast<uint16_t>(v);
    bytes_.push_back(static_cast<char>(u & 0xff));
    bytes_.push_back(static_cast<char>(u >> 8));
  }
  void F32(float f) {
    uint32_t u;
    std::memcpy(&u, &f, 4);
    U32(u);
  }
  void Name(const std::string& s) {
    bytes_.push_back(static_cast<char>(std::min<size_t>(s.size(), 255)));
    bytes_.append(s, 0, std::min<size_t>(s.size(), 255));
  }
  void Raw(const char* p, size_t n) { bytes_.append(p, n); }
  std::string& bytes() { return bytes_; }

 private:
  std::string bytes_;
};

class Reader {
 public:
  Reader(const std::string& b, const std::string& name) : b_(b), name_(name) {}
  void Need(size_t n) const {
    if (pos_ + n > b_.size()) Fail("file ends early (truncated?)");
  }
  [[noreturn]] void Fail(const std::string& why) const {
    throw InputError(name_, 0, why, "byte " + std::to_string(pos_));
  }
  uint32_t U32() {
    Need(4);
    uint32_t v = 0;
    for (int i = 0; i < 4; ++i)
      v |= static_cast<uint32_t>(static_cast<uint8_t>(b_[pos_ + i])) << (8 * i);
    pos_ += 4;
    return v;
  }
  int Count(uint32_t limit, const char* what) {
    const uint32_t v = U32();
    if (v > limit) Fail(std::string(what) + " " + std::to_string(v) + " is implausible");
    return static_cast<int>(v);
  }
  int16_t I16() {
    Need(2);
    const auto lo = static_cast<uint8_t>(b_[pos_]), hi = static_cast<uint8_t>(b_[pos_ + 1]);
    pos_ += 2;
    return static_cast<int16_t>(static_cast<uint16_t>(lo | (hi << 8)));
  }
  float F32() {
    const uint32_t u = U32();
    float f;
    std::memcpy(&f, &u, 4);
    return f;
  }
  std::string Name() {
    Need(1);
    const size_t n = static_cast<uint8_t>(b_[pos_++]);
    Need(n);
    std::string s = b_.substr(pos_, n);
    pos_ += n;
    return s;
  }
  void Skip(size_t n) {
    Need(n);
    pos_ += n;
  }
  size_t pos() const { return pos_; }

 private:
  const std::string& b_;
  const std::string& name_;
  size_t pos_ = 0;
};

void WriteDelta(Writer& w, const SparseDelta& d) {
  w.Name(d.name);
  w.U32(static_cast<uint32_t>(d.vertices.size()));
  const float max_abs = d.displacement.size() ? d.displacement.cwiseAbs().maxCoeff() : 0.0f;
  const float scale = max_abs > 0 ? max_abs / 32767.0f : 1.0f;
  w.F32(scale);
  for (int v : d.vertices) w.U32(static_cast<uint32_t>(v));
  for (Eigen::Index i = 0; i < d.displacement.cols(); ++i)
    for (int c = 0; c < 3; ++c)
      w.I16(static_cast<int16_t>(std::lround(d.displacement(c, i) / scale)));
}

SparseDelta ReadDelta(Reader& r, int vertex_count) {
  SparseDelta d;
  d.name = r.Name();
  const int n = r.Count(static_cast<uint32_t>(vertex_count), "delta vertex count");
  const float scale = r.F32();
  if (!std::isfinite(scale) || scale <= 0) r.Fail("delta '" + d.name + "' has a bad scale");
  d.vertices.resize(static_cast<size_t>(n));
  for (int& v : d.vertices) {
    v = static_cast<int>(r.U32());
    if (v < 0 || v >= vertex_count) r.Fail("delta '" + d.name + "' names a vertex out of range");
  }
  d.displacement.resize(3, n);
  for (int i = 0; i < n; ++i)
    for (int c = 0; c < 3; ++c) d.displacement(c, i) = r.I16() * scale;
  return d;
}

}  // namespace

void SparseDelta::AddTo(Eigen::Matrix3Xf& positions, float weight) const {
  for (size_t i = 0; i < vertices.size(); ++i)
    positions.col(vertices[i]) += weight * displacement.col(static_cast<Eigen::Index>(i));
}

const SparseDelta* FaceAsset::FindShape(const std::string& name) const {
  for (const auto& s : shapes)
    if (s.name == name) return &s;
  return nullptr;
}

const FacePart* FaceAsset::FindPart(const std::string& name) const {
  for (const auto& p : parts)
    if (p.name == name) return &p;
  return nullptr;
}

std::string SerializeFaceAsset(const FaceAsset& a) {
  Writer w;
  w.Raw(kMagic, sizeof kMagic);
  w.U32(kVersion);
  for (Eigen::Index n : {a.neutral.cols(), a.uvs.cols(), a.faces.cols()})
    w.U32(static_cast<uint32_t>(n));
  for (size_t n : {a.parts.size(), a.shapes.size(), a.identities.size(), a.landmarks.size()})
    w.U32(static_cast<uint32_t>(n));
  for (const auto& p : a.parts) {
    w.Name(p.name);
    w.U32(static_cast<uint32_t>(p.first_face));
    w.U32(static_cast<uint32_t>(p.face_count));
  }
  for (Eigen::Index i = 0; i < a.neutral.size(); ++i) w.F32(a.neutral.data()[i]);
  for (Eigen::Index i = 0; i < a.uvs.size(); ++i) w.F32(a.uvs.data()[i]);
  for (Eigen::Index i = 0; i < a.faces.size(); ++i) w.U32(static_cast<uint32_t>(a.faces.data()[i]));
  for (Eigen::Index i = 0; i < a.face_uvs.size(); ++i)
    w.U32(static_cast<uint32_t>(a.face_uvs.data()[i]));
  for (int l : a.landmarks) w.U32(static_cast<uint32_t>(l));
  for (const auto& d : a.shapes) WriteDelta(w, d);
  for (const auto& d : a.identities) WriteDelta(w, d);
  return std::move(w.bytes());
}

FaceAsset ParseFaceAsset(const std::string& bytes, const std::string& name) {
  Reader r(bytes, name);
  r.Need(sizeof kMagic);
  if (bytes.compare(0, sizeof kMagic, kMagic, sizeof kMagic) != 0)
    r.Fail("is not a facestudy face asset (no FSFACE01 magic)");
  r.Skip(sizeof kMagic);
  if (r.U32() != kVersion) r.Fail("has a face asset version this program does not read");
  constexpr uint32_t kMax = 1u << 22;
  const int nv = r.Count(kMax, "vertex count"), nt = r.Count(kMax, "uv count"),
            nf = r.Count(kMax, "face count"), np = r.Count(64, "part count"),
            ns = r.Count(1024, "shape count"), ni = r.Count(1024, "identity count"),
            nl = r.Count(1024, "landmark count");
  FaceAsset a;
  for (int i = 0; i < np; ++i) {
    FacePart p;
    p.name = r.Name();
    p.first_face = r.Count(static_cast<uint32_t>(nf), "part first face");
    p.face_count = r.Count(static_cast<uint32_t>(nf - p.first_face), "part face count");
    a.parts.push_back(p);
  }
  r.Need(static_cast<size_t>(nv) * 12 + static_cast<size_t>(nt) * 8 + static_cast<size_t>(nf) * 24);
  a.neutral.resize(3, nv);
  for (Eigen::Index i = 0; i < a.neutral.size(); ++i) a.neutral.data()[i] = r.F32();
  a.uvs.resize(2, nt);
  for (Eigen::Index i = 0; i < a.uvs.size(); ++i) a.uvs.data()[i] = r.F32();
  auto indices = [&](Eigen::Matrix3Xi& m, int limit, const char* what) {
    m.resize(3, nf);
    for (Eigen::Index i = 0; i < m.size(); ++i) {
      const uint32_t v = r.U32();
      if (v >= static_cast<uint32_t>(limit)) r.Fail(std::string(what) + " index out of range");
      m.data()[i] = static_cast<int>(v);
    }
  };
  indices(a.faces, nv, "face vertex");
  indices(a.face_uvs, nt, "face uv");
  for (int i = 0; i < nl; ++i)
    a.landmarks.push_back(r.Count(static_cast<uint32_t>(nv - 1), "landmark"));
  for (int i = 0; i < ns; ++i) a.shapes.push_back(ReadDelta(r, nv));
  for (int i = 0; i < ni; ++i) a.identities.push_back(ReadDelta(r, nv));
  if (r.pos() != bytes.size()) r.Fail("has bytes after the last identity component");
  return a;
}

}  // namespace facestudy::model
