#include "stimuli/mocap/c3d.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>

#include "facestudy/common/atomic_output.h"
#include "facestudy/common/input_error.h"
#include "facestudy/common/text_fields.h"

#include "stimuli/mocap/c3d_codec.h"

namespace facestudy::mocap {
namespace {

using c3d_detail::Codec;
using c3d_detail::kBlock;
using c3d_detail::kMagic;

class ParameterWriter {
 public:
  explicit ParameterWriter(const Codec& c) : c_(c) {}
  void Group(int id, const std::string& name) {
    Header(name, -id);
    c_.PutI16(out_, 3);  // offset: 2 bytes of this word + 1 byte description length
    out_.push_back(0);
  }
  void Int16(int group, const std::string& name, const std::vector<int>& values,
             bool scalar = true) {
    std::string data;
    for (int v : values) c_.PutI16(data, static_cast<int16_t>(v));
    Param(group, name, 2, scalar ? std::vector<int>{} : std::vector<int>{int(values.size())}, data);
  }
  void Float(int group, const std::string& name, float v) {
    std::string data;
    c_.PutF32(data, v);
    Param(group, name, 4, {}, data);
  }
  void Chars(int group, const std::string& name, const std::vector<std::string>& values,
             int width) {
    std::string data;
    for (const auto& v : values) {
      std::string s = v.substr(0, static_cast<size_t>(width));
      s.resize(static_cast<size_t>(width), ' ');
      data += s;
    }
    std::vector<int> dims{width};
    if (values.size() != 1 || name == "LABELS" || name == "DESCRIPTIONS")
      dims.push_back(int(values.size()));
    Param(group, name, -1, dims, data);
  }
  std::string Finish(int* blocks) {
    out_.push_back(0), out_.push_back(0);  // terminator
    *blocks = static_cast<int>((out_.size() + 4 + kBlock - 1) / kBlock);
    return out_;
  }

 private:
  void Header(const std::string& name, int id) {
    out_.push_back(static_cast<char>(name.size()));
    out_.push_back(static_cast<char>(static_cast<int8_t>(id)));
    out_ += name;
  }
  void Param(int group, const std::string& name, int type, const std::vector<int>& dims,
             const std::string& data) {
    Header(name, group);
    // offset from this word to the next entry: 2 (offset) + 1 (type) + 1 (ndims) + dims
    // + data + 1 (description length)
    const size_t offset = 2 + 1 + 1 + dims.size() + data.size() + 1;
    c_.PutI16(out_, static_cast<int16_t>(offset));
    out_.push_back(static_cast<char>(static_cast<int8_t>(type)));
    out_.push_back(static_cast<char>(dims.size()));
    for (int d : dims) out_.push_back(static_cast<char>(d));
    out_ += data;
    out_.push_back(0);
  }
  const Codec& c_;
  std::string out_;
};

// The point data: per frame and marker x, y, z and the residual (-1: missing), as floats
// or as int16 in units of `scale` mm.
void AppendPointData(const MarkerSequence& seq, const Codec& c, bool float_data, double scale,
                     std::string& out) {
  const int points = seq.markers(), frames = seq.frames();
  for (int f = 0; f < frames; ++f) {
    for (int m = 0; m < points; ++m) {
      const bool miss = seq.missing(f, m);
      const Eigen::Vector3d v = miss ? Eigen::Vector3d::Zero() : seq.at(f, m);
      if (float_data) {
        for (int k = 0; k < 3; ++k) c.PutF32(out, static_cast<float>(v[k]));
        c.PutF32(out, miss ? -1.0f : 0.0f);
      } else {
        for (int k = 0; k < 3; ++k) {
          const double q = std::round(v[k] / scale);
          c.PutI16(out, static_cast<int16_t>(std::clamp(q, -32767.0, 32767.0)));
        }
        c.PutI16(out, miss ? -1 : 0);
      }
    }
  }
}

}  // namespace

std::string SerializeC3d(const MarkerSequence& seq, const C3dWriteOptions& options) {
  const Codec c(options.processor);
  const int points = seq.markers();
  const int frames = seq.frames();
  double scale = -1.0;
  if (!options.float_data) {
    double maxabs = 0.0;
    for (Eigen::Index i = 0; i < seq.positions.cols(); ++i)
      if (!std::isnan(seq.positions(0, i)))
        maxabs = std::max(maxabs, seq.positions.col(i).cwiseAbs().maxCoeff());
    scale = options.int16_scale > 0 ? options.int16_scale : std::max(maxabs / 32000.0, 1e-4);
  }
  size_t label_width = 4;
  for (const auto& l : seq.labels) label_width = std::max(label_width, l.size());
  label_width = std::min<size_t>(label_width, 255);

  // Parameter section; DATA_START depends on its size, so build it twice.
  auto build = [&](int data_start, int* blocks) {
    ParameterWriter w(c);
    w.Group(1, "POINT");
    w.Int16(1, "USED", {points});
    w.Int16(1, "FRAMES", {std::min(frames, 32767)});
    w.Int16(1, "DATA_START", {data_start});
    w.Float(1, "SCALE", static_cast<float>(scale));
    w.Float(1, "RATE", static_cast<float>(seq.rate_hz));
    w.Chars(1, "UNITS", {"mm"}, 2);
    // Up to 255 labels per LABELS parameter, as the format allows.
    for (int k = 0; k * 255 < std::max(points, 1); ++k) {
      std::vector<std::string> chunk(seq.labels.begin() + std::min(points, k * 255),
                                     seq.labels.begin() + std::min(points, (k + 1) * 255));
      w.Chars(1, k == 0 ? "LABELS" : "LABELS" + std::to_string(k + 1), chunk, int(label_width));
    }
    w.Group(2, "ANALOG");
    w.Int16(2, "USED", {0});
    w.Float(2, "RATE", static_cast<float>(seq.rate_hz));
    w.Group(3, "TRIAL");
    const int start = seq.first_frame, end = seq.first_frame + std::max(frames, 1) - 1;
    w.Int16(3, "ACTUAL_START_FIELD", {start & 0xffff, start >> 16}, false);
    w.Int16(3, "ACTUAL_END_FIELD", {end & 0xffff, end >> 16}, false);
    w.Group(4, "MANUFACTURER");
    w.Chars(4, "COMPANY", {"facestudy"}, 9);
    return w.Finish(blocks);
  };
  int blocks = 0;
  build(2, &blocks);
  const int data_start = 2 + blocks;
  std::string params = build(data_start, &blocks);

  std::string out;
  out.reserve(static_cast<size_t>(data_start - 1) * kBlock + size_t(frames) * size_t(points) * 16);
  // Header block.
  out.push_back(2), out.push_back(static_cast<char>(kMagic));
  c.PutI16(out, static_cast<int16_t>(points));
  c.PutI16(out, 0);  // analog words per frame
  c.PutI16(out, static_cast<int16_t>(std::min(seq.first_frame, 65535)));
  c.PutI16(out, static_cast<int16_t>(std::min(seq.first_frame + std::max(frames, 1) - 1, 65535)));
  c.PutI16(out, 10);  // max interpolation gap
  c.PutF32(out, static_cast<float>(scale));
  c.PutI16(out, static_cast<int16_t>(data_start));
  c.PutI16(out, 0);  // analog samples per frame
  c.PutF32(out, static_cast<float>(seq.rate_hz));
  out.resize(kBlock, '\0');
  // Parameter section.
  out.push_back(1), out.push_back(static_cast<char>(kMagic));
  out.push_back(static_cast<char>(blocks));
  out.push_back(static_cast<char>(static_cast<int>(options.processor)));
  out += params;
  out.resize(static_cast<size_t>(data_start - 1) * kBlock, '\0');
  AppendPointData(seq, c, options.float_data, scale, out);
  const size_t padded = (out.size() + kBlock - 1) / kBlock * kBlock;
  out.resize(padded, '\0');
  return out;
}

void WriteC3d(const MarkerSequence& seq, const std::filesystem::path& path,
              const C3dWriteOptions& options) {
  WriteFileAtomically(path, SerializeC3d(seq, options));
}

}  // namespace facestudy::mocap
