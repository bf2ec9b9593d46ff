#pragma once
// Internal to the C3D reader and writer: the block size, the parameter section's magic
// byte, and the byte-order and float-format codec of each processor type (Intel, DEC,
// MIPS).

#include <bit>
#include <cstdint>
#include <cstring>
#include <string>

#include "stimuli/mocap/c3d.h"

namespace facestudy::mocap::c3d_detail {

constexpr int kBlock = 512;
constexpr uint8_t kMagic = 0x50;

// Byte-order and float-format codec for one processor type.
class Codec {
 public:
  explicit Codec(C3dProcessor p) : p_(p) {}

  int16_t I16(const uint8_t* b) const {
    const uint16_t u =
        p_ == C3dProcessor::kMips ? uint16_t(b[0] << 8 | b[1]) : uint16_t(b[1] << 8 | b[0]);
    return static_cast<int16_t>(u);
  }
  float F32(const uint8_t* b) const {
    uint8_t le[4] = {0, 0, 0, 0};
    switch (p_) {
      case C3dProcessor::kIntel:
        std::memcpy(le, b, 4);
        break;
      case C3dProcessor::kMips:
        le[0] = b[3], le[1] = b[2], le[2] = b[1], le[3] = b[0];
        break;
      case C3dProcessor::kDec:
        // VAX F-float: the two 16-bit halves are swapped relative to IEEE, and the
        // exponent bias and hidden-bit position make the value 4x the IEEE reading.
        le[0] = b[2], le[1] = b[3], le[2] = b[0], le[3] = b[1];
        if ((le[3] & 0x7f) == 0 && (le[2] & 0x80) == 0) return 0.0f;
        return LittleFloat(le) / 4.0f;
    }
    return LittleFloat(le);
  }
  void PutI16(std::string& out, int16_t v) const {
    const auto u = static_cast<uint16_t>(v);
    if (p_ == C3dProcessor::kMips) {
      out.push_back(char(u >> 8)), out.push_back(char(u & 0xff));
    } else {
      out.push_back(char(u & 0xff)), out.push_back(char(u >> 8));
    }
  }
  void PutF32(std::string& out, float v) const {
    if (p_ == C3dProcessor::kDec) v *= 4.0f;
    uint32_t u;
    std::memcpy(&u, &v, 4);
    uint8_t le[4] = {uint8_t(u), uint8_t(u >> 8), uint8_t(u >> 16), uint8_t(u >> 24)};
    if (p_ == C3dProcessor::kDec && v == 0.0f) std::memset(le, 0, 4);
    switch (p_) {
      case C3dProcessor::kIntel:
        out.append(reinterpret_cast<char*>(le), 4);
        break;
      case C3dProcessor::kMips:
        for (int i = 3; i >= 0; --i) out.push_back(char(le[i]));
        break;
      case C3dProcessor::kDec:
        out.push_back(char(le[2])), out.push_back(char(le[3]));
        out.push_back(char(le[0])), out.push_back(char(le[1]));
        break;
    }
  }

 private:
  static float LittleFloat(const uint8_t* le) {
    uint32_t u =
        uint32_t(le[0]) | uint32_t(le[1]) << 8 | uint32_t(le[2]) << 16 | uint32_t(le[3]) << 24;
    float f;
    std::memcpy(&f, &u, 4);
    return f;
  }
  C3dProcessor p_;
};

}  // namespace facestudy::mocap::c3d_detail
