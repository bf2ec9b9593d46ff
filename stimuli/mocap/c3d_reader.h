#pragma once
// Internal to the C3D reader: its parameters and the reader's state.

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "facestudy/common/input_error.h"
#include "stimuli/mocap/c3d.h"
#include "stimuli/mocap/c3d_codec.h"

namespace facestudy::mocap::c3d_detail {

struct Parameter {
  int type = 0;  // -1 char, 1 byte, 2 int16, 4 float
  std::vector<int> dims;
  const uint8_t* data = nullptr;
  size_t count() const {
    size_t n = 1;
    for (int d : dims) n *= static_cast<size_t>(d);
    return n;
  }
};

class Reader {
 public:
  Reader(std::string_view bytes, std::string name, C3dInfo* info)
      : b_(reinterpret_cast<const uint8_t*>(bytes.data())),
        size_(bytes.size()),
        name_(std::move(name)),
        info_(info) {}

  MarkerSequence Read();

 private:
  [[noreturn]] void Fail(const std::string& place, const std::string& problem) const {
    throw InputError(name_, 0, problem, place);
  }
  void Warn(const std::string& w) { info_->warnings.push_back(w); }
  // Where the samples are and how many.
  struct Layout {
    int points = 0, first_frame = 1, analog_per_frame = 0, frames = 0;
    double rate = 0;         // Hz
    size_t word_size = 2;    // bytes: 2 (int16) or 4 (float)
    size_t data_offset = 0;  // bytes
  };
  void ReadParameterSection();
  Layout ReadLayout();
  std::vector<std::string> ReadLabels(int points);
  double UnitsToMm();
  int AnalogWordsPerFrame(int h_analog_per_frame, int h_analog_samples, double rate);
  int DeclaredFrames(int h_first, int h_last);
  int FramesHeld(int declared, size_t data_offset, size_t frame_bytes);
  void WarnDisagree(const std::string& what, double header, double param);
  void ParseParameters(size_t start, int declared_blocks);
  const Parameter* Find(const std::string& group, const std::string& name) const {
    auto it = params_.find(group + ":" + name);
    return it == params_.end() ? nullptr : &it->second;
  }
  std::optional<double> Number(const std::string& group, const std::string& name,
                               size_t i = 0) const;
  std::vector<std::string> Strings(const std::string& group, const std::string& name) const;
  // Number() as an integer of at most 16 bits, signed or not (C3D integers are int16, and
  // writers store unsigned counts in them); a value outside -65536..65535 or a fraction
  // (a float parameter gone wrong) fails, rather than wrapping.
  std::optional<int> Integer(const std::string& group, const std::string& name,
                             size_t i = 0) const {
    const std::optional<double> v = Number(group, name, i);
    if (!v) return std::nullopt;
    if (!(*v >= -65536.0 && *v <= 65535.0) || *v != static_cast<double>(static_cast<int>(*v)))
      Fail("parameter " + group + ":" + name, "is not a 16-bit integer");
    return static_cast<int>(*v);
  }

  const uint8_t* b_;
  size_t size_;
  std::string name_;
  C3dInfo* info_;
  Codec codec_{C3dProcessor::kIntel};
  std::map<std::string, Parameter> params_;
};

}  // namespace facestudy::mocap::c3d_detail
