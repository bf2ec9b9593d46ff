#include "stimuli/model/gltf_document.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <fstream>

#include "facestudy/common/input_error.h"
#include "facestudy/common/regular_file.h"

namespace facestudy::model {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

constexpr uint32_t kGlbMagic = 0x46546C67, kJsonChunk = 0x4E4F534A, kBinChunk = 0x004E4942;

uint32_t U32(const std::string& s, size_t at) {
  uint32_t v;
  std::memcpy(&v, s.data() + at, 4);
  return v;
}

std::string ReadWhole(const fs::path& path, const std::string& source) {
  RequireRegularFile(path);
  std::error_code ec;
  const auto size = fs::file_size(path, ec);
  if (ec) throw InputError(source, 0, "cannot be read: " + ec.message());
  if (size > kGltfMaxBytes) throw InputError(source, 0, "is over the 1 GiB limit of a glTF file");
  std::ifstream in(path, std::ios::binary);
  std::string bytes(static_cast<size_t>(size), '\0');
  if (!in.read(bytes.data(), static_cast<std::streamsize>(size)))
    throw InputError(source, 0, "cannot be read");
  return bytes;
}

int Base64Value(unsigned char c) {
  if (c >= 'A' && c <= 'Z') return c - 'A';
  if (c >= 'a' && c <= 'z') return c - 'a' + 26;
  if (c >= '0' && c <= '9') return c - '0' + 52;
  if (c == '+') return 62;
  if (c == '/') return 63;
  return -1;
}

// Decodes base64 text; false for a character outside the alphabet or a cut-off group.
bool DecodeBase64(const std::string& text, size_t from, std::string* out) {
  uint32_t acc = 0;
  int bits = 0;
  size_t pad = 0;
  for (size_t i = from; i < text.size(); ++i) {
    const unsigned char c = static_cast<unsigned char>(text[i]);
    if (c == '=') {
      ++pad;
      continue;
    }
    const int v = Base64Value(c);
    if (v < 0 || pad > 0) return false;
    acc = (acc << 6) | static_cast<uint32_t>(v);
    bits += 6;
    if (bits >= 8) {
      bits -= 8;
      out->push_back(static_cast<char>((acc >> bits) & 0xFF));
    }
  }
  return pad <= 2 && bits < 6;
}

int ComponentBytes(int type) {
  switch (type) {
    case 5120:  // BYTE
    case 5121:  // UNSIGNED_BYTE
      return 1;
    case 5122:  // SHORT
    case 5123:  // UNSIGNED_SHORT
      return 2;
    case 5125:  // UNSIGNED_INT
    case 5126:  // FLOAT
      return 4;
    default:
      return 0;
  }
}

double Component(const uint8_t* p, int type, bool normalized) {
  switch (type) {
    case 5120: {
      const double v = static_cast<int8_t>(*p);
      return normalized ? std::max(v / 127.0, -1.0) : v;
    }
    case 5121:
      return normalized ? *p / 255.0 : *p;
    case 5122: {
      int16_t v;
      std::memcpy(&v, p, 2);
      return normalized ? std::max(v / 32767.0, -1.0) : v;
    }
    case 5123: {
      uint16_t v;
      std::memcpy(&v, p, 2);
      return normalized ? v / 65535.0 : v;
    }
    case 5125: {
      uint32_t v;
      std::memcpy(&v, p, 4);
      return v;
    }
    default: {
      float v;
      std::memcpy(&v, p, 4);
      return v;
    }
  }
}

// json[key] when it is an array, otherwise an empty one.
const json& ArrayAt(const json& j, const char* key) {
  static const json empty = json::array();
  const auto it = j.find(key);
  return it != j.end() && it->is_array() ? *it : empty;
}

int TypeComponents(const std::string& type) {
  return type == "SCALAR" ? 1 : type == "VEC2" ? 2 : type == "VEC3" ? 3 : type == "VEC4" ? 4 : 0;
}

}  // namespace

void GltfDocument::Fail(const std::string& place, const std::string& problem) const {
  throw InputError(source_, 0, problem, place);
}

int GltfDocument::IndexAt(const json& object, const char* key, uint64_t limit, int fallback,
                          const std::string& place) const {
  if (!object.is_object() || !object.contains(key)) return fallback;
  const json& v = object[key];
  if (!v.is_number_integer() || v.get<int64_t>() < 0 ||
      static_cast<uint64_t>(v.get<int64_t>()) >= limit)
    Fail(place, std::string("\"") + key + "\" is not an index below " + std::to_string(limit));
  return static_cast<int>(v.get<int64_t>());
}

GltfDocument GltfDocument::Read(const fs::path& path) {
  GltfDocument d;
  d.source_ = path.string();
  d.folder_ = path.parent_path();
  const std::string bytes = ReadWhole(path, d.source_);
  std::string text, bin;
  bool has_bin = false;
  if (bytes.size() >= 4 && U32(bytes, 0) == kGlbMagic) {
    if (bytes.size() < 20) d.Fail("byte 0", "a GLB shorter than its 12-byte header and a chunk");
    if (U32(bytes, 4) != 2)
      d.Fail("byte 4", "GLB version " + std::to_string(U32(bytes, 4)) + ", not 2");
    if (U32(bytes, 8) != bytes.size())
      d.Fail("byte 8", "the header gives a length of " + std::to_string(U32(bytes, 8)) +
                           " bytes, the file has " + std::to_string(bytes.size()));
    for (size_t at = 12, chunk = 0; at < bytes.size(); ++chunk) {
      if (bytes.size() - at < 8) d.Fail("byte " + std::to_string(at), "a cut-off chunk header");
      const uint64_t len = U32(bytes, at), type = U32(bytes, at + 4);
      if (len > bytes.size() - at - 8)
        d.Fail("byte " + std::to_string(at), "a chunk runs past the end of the file");
      if (chunk == 0 && type != kJsonChunk)
        d.Fail("byte " + std::to_string(at), "the first chunk is not JSON");
      if (chunk == 0) text = bytes.substr(at + 8, len);
      if (chunk == 1 && type == kBinChunk) bin = bytes.substr(at + 8, len), has_bin = true;
      at += 8 + len;
    }
  } else {
    text = bytes;
  }
  try {
    d.json_ = json::parse(text);
  } catch (const json::exception& e) {
    d.Fail("JSON", std::string("is not valid JSON: ") + e.what());
  }
  if (!d.json_.is_object()) d.Fail("JSON", "the top level is not an object");
  const json& asset = d.json_.value("asset", json::object());
  const std::string version = asset.is_object() ? asset.value("version", std::string()) : "";
  if (version.empty() || version[0] != '2')
    d.Fail("asset.version", "is \"" + version + "\", not a glTF 2.x file");
  const json& buffers = ArrayAt(d.json_, "buffers");
  for (size_t i = 0; i < buffers.size(); ++i) {
    const std::string place = "buffers[" + std::to_string(i) + "]";
    const json& b = buffers[i];
    if (!b.is_object() || !b.contains("byteLength") || !b["byteLength"].is_number_unsigned())
      d.Fail(place, "has no byteLength");
    const uint64_t length = b["byteLength"].get<uint64_t>();
    std::string data;
    if (b.contains("uri")) {
      if (!b["uri"].is_string()) d.Fail(place, "uri is not a string");
      data = d.ReadUri(b["uri"].get<std::string>(), place);
    } else if (i == 0 && has_bin) {
      data = bin;
    } else {
      d.Fail(place, "has no uri and no GLB BIN chunk");
    }
    if (data.size() < length)
      d.Fail(place, "holds " + std::to_string(data.size()) + " bytes, byteLength is " +
                        std::to_string(length));
    d.buffers_.push_back(std::move(data));
  }
  return d;
}

std::string GltfDocument::ReadUri(const std::string& uri, const std::string& place) const {
  if (uri.rfind("data:", 0) == 0) {
    const size_t comma = uri.find(',');
    if (comma == std::string::npos || uri.rfind(";base64", comma) == std::string::npos)
      Fail(place, "a data URI that is not base64");
    std::string out;
    if (!DecodeBase64(uri, comma + 1, &out)) Fail(place, "a data URI with broken base64");
    return out;
  }
  if (uri.find(':') != std::string::npos || uri.find('%') != std::string::npos ||
      uri.find('\\') != std::string::npos)
    Fail(place, "uri \"" + uri + "\" is not a plain relative file name");
  const fs::path rel(uri);
  if (rel.is_absolute() || rel.empty()) Fail(place, "uri \"" + uri + "\" is not relative");
  std::error_code ec;
  const fs::path base = fs::weakly_canonical(folder_.empty() ? fs::path(".") : folder_, ec);
  const fs::path file = fs::weakly_canonical(base / rel, ec);
  const auto [b_end, f_it] = std::mismatch(base.begin(), base.end(), file.begin(), file.end());
  if (ec || b_end != base.end())
    Fail(place, "uri \"" + uri + "\" leads outside the folder of the glTF file");
  if (!fs::is_regular_file(file, ec)) Fail(place, "uri \"" + uri + "\" is not a file");
  return ReadWhole(file, source_ + ": " + uri);
}

GltfDocument::Raw GltfDocument::View(int view, uint64_t offset, uint64_t count, int type,
                                     int components, const std::string& place) const {
  const json& views = ArrayAt(json_, "bufferViews");
  if (view < 0 || static_cast<size_t>(view) >= views.size())
    Fail(place, "bufferView " + std::to_string(view) + " does not exist");
  const json& v = views[static_cast<size_t>(view)];
  const int buffer = IndexAt(v, "buffer", buffers_.size(), -1, place);
  if (buffer < 0) Fail(place, "its bufferView has no buffer");
  const auto u64 = [&](const char* key) -> uint64_t {
    if (!v.contains(key)) return 0;
    if (!v[key].is_number_unsigned()) Fail(place, std::string("bufferView ") + key + " is bad");
    return v[key].get<uint64_t>();
  };
  const uint64_t view_offset = u64("byteOffset"), view_length = u64("byteLength");
  const std::string& data = buffers_[static_cast<size_t>(buffer)];
  if (view_offset > data.size() || view_length > data.size() - view_offset)
    Fail(place, "its bufferView runs past the end of buffer " + std::to_string(buffer));
  Raw r;
  r.component_type = type, r.components = components, r.count = count;
  const uint64_t element = static_cast<uint64_t>(ComponentBytes(type)) * components;
  r.stride = u64("byteStride");
  if (r.stride == 0) r.stride = element;
  if (r.stride < element) Fail(place, "byteStride is shorter than an element");
  if (count > 0 && (offset > view_length || (count - 1) > (view_length - offset) / r.stride ||
                    (count - 1) * r.stride + element > view_length - offset))
    Fail(place, "the accessor runs past the end of its bufferView");
  r.data = reinterpret_cast<const uint8_t*>(data.data()) + view_offset + offset;
  return r;
}

uint64_t GltfDocument::Count(int index, const std::string& place) const {
  const json& accessors = ArrayAt(json_, "accessors");
  if (index < 0 || static_cast<size_t>(index) >= accessors.size())
    Fail(place, "accessor " + std::to_string(index) + " does not exist");
  const json& a = accessors[static_cast<size_t>(index)];
  if (!a.is_object() || !a.contains("count") || !a["count"].is_number_unsigned())
    Fail(place, "accessor " + std::to_string(index) + " has no count");
  const uint64_t count = a["count"].get<uint64_t>();
  if (count > kGltfMaxElements)
    Fail(place, "accessor " + std::to_string(index) + " has " + std::to_string(count) +
                    " elements, over the limit of 16,777,216");
  return count;
}

std::vector<double> GltfDocument::Numbers(int index, int components,
                                          const std::string& place) const {
  const uint64_t count = Count(index, place);
  const json& a = ArrayAt(json_, "accessors")[static_cast<size_t>(index)];
  const std::string type = a.value("type", std::string());
  if (TypeComponents(type) != components)
    Fail(place, "accessor " + std::to_string(index) + " is " + type + ", expected " +
                    (components == 1 ? "SCALAR" : "VEC" + std::to_string(components)));
  const int ctype = a.value("componentType", 0);
  if (ComponentBytes(ctype) == 0) Fail(place, "componentType " + std::to_string(ctype));
  const bool normalized = a.value("normalized", false);
  std::vector<double> out(count * static_cast<uint64_t>(components), 0.0);
  const auto fill = [&](const Raw& r, const std::vector<uint32_t>* rows) {
    const int bytes = ComponentBytes(r.component_type);
    for (uint64_t i = 0; i < r.count; ++i) {
      const uint64_t row = rows ? (*rows)[i] : i;
      for (int c = 0; c < components; ++c)
        out[row * components + c] = Component(
            r.data + i * r.stride + static_cast<uint64_t>(c) * bytes, r.component_type, normalized);
    }
  };
  const int view = IndexAt(a, "bufferView", UINT32_MAX, -1, place);
  const uint64_t offset = a.value("byteOffset", uint64_t{0});
  if (view >= 0) fill(View(view, offset, count, ctype, components, place), nullptr);
  if (a.contains("sparse")) {
    const json& s = a["sparse"];
    const std::string sp = place + " (sparse)";
    if (!s.is_object() || !s.value("count", json()).is_number_unsigned() ||
        !s.value("indices", json()).is_object() || !s.value("values", json()).is_object())
      Fail(sp, "needs count, indices and values");
    const uint64_t n = s["count"].get<uint64_t>();
    if (n > count) Fail(sp, "more sparse values than elements");
    const json& si = s["indices"];
    const int itype = si.value("componentType", 0);
    if (itype != 5121 && itype != 5123 && itype != 5125) Fail(sp, "indices are not unsigned");
    const Raw ri = View(IndexAt(si, "bufferView", UINT32_MAX, -1, sp),
                        si.value("byteOffset", uint64_t{0}), n, itype, 1, sp);
    std::vector<uint32_t> rows(n);
    for (uint64_t i = 0; i < n; ++i) {
      const double r = Component(ri.data + i * ri.stride, itype, false);
      if (r >= static_cast<double>(count)) Fail(sp, "an index past the accessor's count");
      rows[i] = static_cast<uint32_t>(r);
    }
    const json& sv = s["values"];
    fill(View(IndexAt(sv, "bufferView", UINT32_MAX, -1, sp), sv.value("byteOffset", uint64_t{0}), n,
              ctype, components, sp),
         &rows);
  }
  return out;
}

std::vector<float> GltfDocument::Floats(int index, int components, const std::string& place) const {
  const std::vector<double> d = Numbers(index, components, place);
  std::vector<float> f(d.size());
  for (size_t i = 0; i < d.size(); ++i) {
    if (!std::isfinite(d[i])) Fail(place, "a number that is not finite");
    f[i] = static_cast<float>(d[i]);
  }
  return f;
}

std::vector<uint32_t> GltfDocument::Indices(int index, const std::string& place) const {
  const json& a = ArrayAt(json_, "accessors");
  const int type =
      Count(index, place) > 0 ? a[static_cast<size_t>(index)].value("componentType", 0) : 5125;
  if (type != 5121 && type != 5123 && type != 5125)
    Fail(place, "indices are not unsigned integers (componentType " + std::to_string(type) + ")");
  const std::vector<double> d = Numbers(index, 1, place);
  return std::vector<uint32_t>(d.begin(), d.end());
}

std::string GltfDocument::ImageBytes(int index) const {
  const std::string place = "images[" + std::to_string(index) + "]";
  const json& images = ArrayAt(json_, "images");
  if (index < 0 || static_cast<size_t>(index) >= images.size()) Fail(place, "does not exist");
  const json& im = images[static_cast<size_t>(index)];
  if (im.contains("uri") && im["uri"].is_string())
    return ReadUri(im["uri"].get<std::string>(), place);
  const int view = IndexAt(im, "bufferView", UINT32_MAX, -1, place);
  if (view < 0) Fail(place, "has neither uri nor bufferView");
  const json& views = ArrayAt(json_, "bufferViews");
  if (static_cast<size_t>(view) >= views.size()) Fail(place, "its bufferView does not exist");
  const uint64_t length = views[static_cast<size_t>(view)].value("byteLength", uint64_t{0});
  const Raw r = View(view, 0, length, 5121, 1, place);
  return std::string(reinterpret_cast<const char*>(r.data), length);
}

}  // namespace facestudy::model
