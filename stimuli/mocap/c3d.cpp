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
#include "facestudy/common/units.h"

#include "stimuli/mocap/c3d_reader.h"

namespace facestudy::mocap {
namespace c3d_detail {

// The header, the parameter section's start and processor type, and the parameters.
void Reader::ReadParameterSection() {
  if (size_ < kBlock)
    Fail("", "truncated: " + std::to_string(size_) + " bytes, shorter than the 512-byte header");
  if (b_[1] != kMagic) {
    std::ostringstream s;
    s << "not a C3D file: byte 2 is 0x" << std::hex << int(b_[1]) << ", expected 0x50";
    Fail("header", s.str());
  }
  const int param_block = b_[0];
  if (param_block < 1) Fail("header", "parameter section starts at block 0");
  const size_t pstart = static_cast<size_t>(param_block - 1) * kBlock;
  if (pstart + 4 > size_) Fail("header", "truncated before the parameter section");
  const int proc = b_[pstart + 3];
  if (proc < 84 || proc > 86)
    Fail("parameter section", "unknown processor type " + std::to_string(proc) +
                                  " (expected 84 Intel, 85 DEC or 86 MIPS)");
  info_->processor = static_cast<C3dProcessor>(proc);
  codec_ = Codec(info_->processor);
  ParseParameters(pstart, b_[pstart + 2]);
}

// Where the samples are and how many: the header, reconciled with the parameters (which
// win where they disagree, with a warning), and the file's real length.
// Analog words per frame: header word 3, or ANALOG:USED x (ANALOG:RATE / POINT:RATE).
int Reader::AnalogWordsPerFrame(int h_analog_per_frame, int h_analog_samples, double rate) {
  int analog_per_frame = h_analog_per_frame;
  info_->analog_samples_per_frame = h_analog_samples;
  info_->analog_channels = h_analog_samples > 0 ? h_analog_per_frame / h_analog_samples : 0;
  if (auto used = Integer("ANALOG", "USED")) {
    const int ch = static_cast<uint16_t>(*used);
    int spf = h_analog_samples;
    if (auto ar = Number("ANALOG", "RATE"); ar && *ar > 0) {
      if (!(*ar / rate <= 65535)) Fail("parameter ANALOG:RATE", "is over 65535 times POINT:RATE");
      spf = static_cast<int>(std::lround(*ar / rate));
    }
    const long long words = static_cast<long long>(ch) * spf;
    if (words > 1'000'000)
      Fail("parameter ANALOG:USED", "gives over a million analog samples per frame");
    if (words != h_analog_per_frame)
      WarnDisagree("analog samples per frame", h_analog_per_frame, static_cast<double>(words));
    info_->analog_channels = ch;
    info_->analog_samples_per_frame = spf;
    analog_per_frame = ch * spf;
  }

  return analog_per_frame;
}

// The frame count the file declares: header words 4-5, POINT:FRAMES, and for files of
// more than 65535 frames TRIAL:ACTUAL_START_FIELD / ACTUAL_END_FIELD.
int Reader::DeclaredFrames(int h_first, int h_last) {
  int declared = h_last >= h_first ? h_last - h_first + 1 : 0;
  if (auto pf = Integer("POINT", "FRAMES")) {
    int p = *pf;
    if (p < 0) p += 65536;  // stored as signed int16 by writers that mean unsigned
    if (p != declared && !(declared == 65535 || p == 65535))
      WarnDisagree("frame count", declared, p);
    if (p > declared) declared = p;
  }
  if (auto end_field = Integer("TRIAL", "ACTUAL_END_FIELD", 0)) {
    auto hi = Integer("TRIAL", "ACTUAL_END_FIELD", 1);
    auto lo_start = Integer("TRIAL", "ACTUAL_START_FIELD", 0);
    auto hi_start = Integer("TRIAL", "ACTUAL_START_FIELD", 1);
    if (hi && lo_start && hi_start) {
      auto u16 = [](int v) { return static_cast<long>(static_cast<uint16_t>(v)); };
      const long e = u16(*end_field) + (u16(*hi) << 16);
      const long s = u16(*lo_start) + (u16(*hi_start) << 16);
      if (e >= s && e - s + 1 > declared && declared >= 65535)
        declared = static_cast<int>(e - s + 1);
    }
  }
  return declared;
}

void Reader::WarnDisagree(const std::string& what, double header, double param) {
  std::ostringstream s;
  s << "header says " << what << " " << header << " but the parameters say " << param;
  Warn(s.str());
}

Reader::Layout Reader::ReadLayout() {
  // Header words (1-based word numbers as in the C3D manual).
  auto word = [&](int w) {
    return static_cast<int>(static_cast<uint16_t>(codec_.I16(b_ + 2 * (w - 1))));
  };
  const int h_points = word(2);
  const int h_analog_per_frame = word(3);
  const int h_first = word(4);
  const int h_last = word(5);
  const float h_scale = codec_.F32(b_ + 12);
  const int h_data_start = word(9);
  const int h_analog_samples = word(10);
  const float h_rate = codec_.F32(b_ + 20);

  int points = h_points;
  if (auto used = Integer("POINT", "USED")) {
    const int u = static_cast<int>(static_cast<uint16_t>(*used));
    if (u != h_points) WarnDisagree("point count", h_points, u), points = u;
  }
  // The comparisons are written so that a NaN on either side disagrees (and warns).
  double rate = h_rate;
  if (auto r = Number("POINT", "RATE"); r && *r > 0 && std::isfinite(*r)) {
    if (!(std::abs(*r - h_rate) <= 1e-3 * std::max(1.0, *r))) WarnDisagree("rate", h_rate, *r);
    rate = *r;
  } else if (r) {
    std::ostringstream w;
    w << "parameter POINT:RATE is " << *r << ", not a frame rate; the header's " << h_rate
      << " is used";
    Warn(w.str());
  }
  if (!(rate > 0) || !std::isfinite(rate)) Fail("header", "frame rate is not positive");
  double scale = h_scale;
  if (auto s = Number("POINT", "SCALE")) {
    if (!(std::abs(*s - h_scale) <= 1e-6 * std::max(1.0, std::abs(*s))))
      WarnDisagree("scale", h_scale, *s);
    scale = *s;
  }
  if (!std::isfinite(scale) || scale == 0)
    Fail("parameter POINT:SCALE", "is not a finite, non-zero number");
  info_->float_data = scale < 0;
  info_->scale = std::abs(scale);
  int data_start = h_data_start;
  if (auto d = Integer("POINT", "DATA_START")) {
    const int ds = static_cast<int>(static_cast<uint16_t>(*d));
    if (ds != h_data_start) {
      WarnDisagree("data start block", h_data_start, ds);
      if (ds >= 2) data_start = ds;
    }
  }
  if (data_start < 2) Fail("header", "data section starts at block " + std::to_string(data_start));

  const int analog_per_frame = AnalogWordsPerFrame(h_analog_per_frame, h_analog_samples, rate);
  Layout l;
  l.first_frame = h_first, l.points = points, l.rate = rate;
  l.analog_per_frame = analog_per_frame;
  l.word_size = info_->float_data ? 4 : 2;
  const size_t frame_bytes =
      (static_cast<size_t>(points) * 4 + static_cast<size_t>(analog_per_frame)) * l.word_size;
  const size_t data_offset = static_cast<size_t>(data_start - 1) * kBlock;
  l.data_offset = data_offset;

  const int declared = DeclaredFrames(h_first, h_last);
  info_->declared_frames = declared;

  l.frames = FramesHeld(declared, data_offset, frame_bytes);
  return l;
}

// The frames the file holds: the declared count, fewer (with a warning) when the file
// ends early; Fail when not one declared frame is there.
int Reader::FramesHeld(int declared, size_t data_offset, size_t frame_bytes) {
  int frames = declared;
  if (data_offset > size_) {
    if (declared > 0)
      Fail("header", "truncated: data section at byte " + std::to_string(data_offset) +
                         " is past the end of the file");
    frames = 0;
  } else if (frame_bytes > 0) {
    const size_t held = (size_ - data_offset) / frame_bytes;
    if (held == 0 && declared > 0)
      Fail("data", "truncated: not one of the " + std::to_string(declared) +
                       " declared frames is in the file");
    if (held < static_cast<size_t>(declared)) {
      Warn("file declares " + std::to_string(declared) + " frames but holds " +
           std::to_string(held) + "; reading " + std::to_string(held));
      frames = static_cast<int>(held);
    }
  }
  return frames;
}

// POINT:LABELS, LABELS2, ...; M001, M002, ... when a file has none.
std::vector<std::string> Reader::ReadLabels(int points) {
  std::vector<std::string> labels = Strings("POINT", "LABELS");
  for (int k = 2; static_cast<int>(labels.size()) < points; ++k) {
    auto more = Strings("POINT", "LABELS" + std::to_string(k));
    if (more.empty()) break;
    labels.insert(labels.end(), more.begin(), more.end());
  }
  if (static_cast<int>(labels.size()) < points) {
    if (Find("POINT", "LABELS") || points == 0)
      Fail("parameter POINT:LABELS",
           std::to_string(labels.size()) + " labels for " + std::to_string(points) + " points");
    Warn("no POINT:LABELS; markers named M001, M002, ...");
    labels.clear();
    for (int m = 0; m < points; ++m) {
      char buf[16];
      std::snprintf(buf, sizeof buf, "M%03d", m + 1);
      labels.emplace_back(buf);
    }
  }
  if (static_cast<int>(labels.size()) > points) labels.resize(static_cast<size_t>(points));

  return labels;
}

// The factor from POINT:UNITS to mm.
double Reader::UnitsToMm() {
  std::vector<std::string> units = Strings("POINT", "UNITS");
  info_->units = units.empty() ? "mm" : units[0];
  // A C3D file's unit is a hint, not a contract: an unknown one is read as mm, with a warning.
  const std::optional<LengthUnit> unit = ParseLengthUnit(info_->units);
  if (!unit && !info_->units.empty())
    Warn("unknown POINT:UNITS '" + info_->units + "', read as mm");
  return MillimetresPer(unit.value_or(LengthUnit::kMm));
}

MarkerSequence Reader::Read() {
  ReadParameterSection();
  const Layout l = ReadLayout();
  MarkerSequence seq;
  seq.rate_hz = l.rate;
  seq.first_frame = l.first_frame;
  seq.labels = ReadLabels(l.points);
  const double to_mm = UnitsToMm();
  const int frames = l.frames, points = l.points;
  const size_t word_size = l.word_size;
  seq.Resize(frames);
  const uint8_t* p = b_ + l.data_offset;
  const double s16 = info_->scale * to_mm;
  for (int f = 0; f < frames; ++f) {
    for (int m = 0; m < points; ++m) {
      double x, y, z, residual;
      if (info_->float_data) {
        x = codec_.F32(p), y = codec_.F32(p + 4), z = codec_.F32(p + 8),
        residual = codec_.F32(p + 12);
        x *= to_mm, y *= to_mm, z *= to_mm;
      } else {
        x = codec_.I16(p) * s16, y = codec_.I16(p + 2) * s16, z = codec_.I16(p + 4) * s16;
        residual = codec_.I16(p + 6);
      }
      p += 4 * word_size;
      if (residual < 0 || !std::isfinite(x) || !std::isfinite(y) || !std::isfinite(z)) continue;
      seq.at(f, m) = Eigen::Vector3d(x, y, z);
    }
    p += static_cast<size_t>(l.analog_per_frame) * word_size;
  }
  return seq;
}

}  // namespace c3d_detail

using c3d_detail::Reader;

MarkerSequence ParseC3d(std::string_view bytes, const std::string& name, C3dInfo* info) {
  C3dInfo local;
  C3dInfo* report = info ? info : &local;
  Reader r(bytes, name, report);
  MarkerSequence seq = r.Read();
  seq.warnings = report->warnings;  // the reader's warnings, as every reader gives them
  return seq;
}

MarkerSequence ReadC3d(const std::filesystem::path& path, C3dInfo* info) {
  return ParseC3d(ReadWholeFile(path.string()), path.string(), info);
}

}  // namespace facestudy::mocap
