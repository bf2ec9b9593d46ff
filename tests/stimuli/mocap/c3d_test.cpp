#include "stimuli/mocap/c3d.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>

#include "facestudy/common/input_error.h"
#include "facestudy/common/random.h"

namespace facestudy::mocap {
namespace {

// A sequence with float-representable coordinates (1/1024 mm steps) and a few missing samples.
MarkerSequence MakeSequence(int frames, int markers, double range_mm = 1500.0) {
  Random rng(42);
  MarkerSequence s;
  s.rate_hz = 120.0;
  for (int m = 0; m < markers; ++m) s.labels.push_back("MK" + std::to_string(m));
  s.Resize(frames);
  for (int f = 0; f < frames; ++f)
    for (int m = 0; m < markers; ++m) {
      if ((f * 7 + m * 3) % 23 == 0) continue;  // missing
      // Multiples of 1/1024 mm below 16384 mm need at most 24 significant bits: exactly
      // representable as float, so a float C3D must give them back unchanged.
      for (int k = 0; k < 3; ++k)
        s.at(f, m)[k] = std::round(rng.Uniform(-range_mm, range_mm) * 1024) / 1024;
    }
  return s;
}

void ExpectSameMissing(const MarkerSequence& a, const MarkerSequence& b) {
  ASSERT_EQ(a.frames(), b.frames());
  ASSERT_EQ(a.markers(), b.markers());
  for (int f = 0; f < a.frames(); ++f)
    for (int m = 0; m < a.markers(); ++m)
      ASSERT_EQ(a.missing(f, m), b.missing(f, m)) << f << " " << m;
}

class C3dProcessorRoundTrip : public ::testing::TestWithParam<C3dProcessor> {};

TEST_P(C3dProcessorRoundTrip, FloatDataIsExact) {
  const MarkerSequence s = MakeSequence(50, 7);
  C3dWriteOptions o;
  o.processor = GetParam();
  C3dInfo info;
  const MarkerSequence r = ParseC3d(SerializeC3d(s, o), "mem.c3d", &info);
  EXPECT_EQ(info.processor, GetParam());
  EXPECT_TRUE(info.float_data);
  EXPECT_TRUE(info.warnings.empty()) << info.warnings.front();
  EXPECT_EQ(r.labels, s.labels);
  EXPECT_EQ(r.rate_hz, 120.0);
  ExpectSameMissing(s, r);
  for (int f = 0; f < s.frames(); ++f)
    for (int m = 0; m < s.markers(); ++m)
      if (!s.missing(f, m)) {
        ASSERT_EQ(r.at(f, m), s.at(f, m))
            << f << " " << m << " diff " << (r.at(f, m) - s.at(f, m)).transpose();
      }
}

TEST_P(C3dProcessorRoundTrip, Int16DataWithinHalfTheScale) {
  const MarkerSequence s = MakeSequence(40, 5, 900.0);
  C3dWriteOptions o;
  o.processor = GetParam();
  o.float_data = false;
  C3dInfo info;
  const MarkerSequence r = ParseC3d(SerializeC3d(s, o), "mem.c3d", &info);
  EXPECT_FALSE(info.float_data);
  ExpectSameMissing(s, r);
  const double tol = info.scale / 2 + 1e-9;
  for (int f = 0; f < s.frames(); ++f)
    for (int m = 0; m < s.markers(); ++m)
      if (!s.missing(f, m)) {
        ASSERT_LE((r.at(f, m) - s.at(f, m)).cwiseAbs().maxCoeff(), tol);
      }
}

INSTANTIATE_TEST_SUITE_P(AllProcessors, C3dProcessorRoundTrip,
                         ::testing::Values(C3dProcessor::kIntel, C3dProcessor::kDec,
                                           C3dProcessor::kMips));

TEST(C3d, ManyLabelsSpillIntoLabels2) {
  const MarkerSequence s = MakeSequence(3, 300);
  const MarkerSequence r = ParseC3d(SerializeC3d(s), "mem.c3d");
  EXPECT_EQ(r.labels, s.labels);
}

std::string Serialized() {
  return SerializeC3d(MakeSequence(20, 3));
}

void ExpectInputError(const std::string& bytes, const std::string& needle) {
  try {
    ParseC3d(bytes, "bad.c3d");
    FAIL() << "no error for " << needle;
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("bad.c3d"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
  }
}

TEST(C3dBadInput, TruncatedHeader) {
  ExpectInputError(Serialized().substr(0, 300), "truncated");
}

TEST(C3dBadInput, TruncatedParameters) {
  ExpectInputError(Serialized().substr(0, 530), "truncated");
}

TEST(C3dBadInput, WrongMagicByte) {
  std::string b = Serialized();
  b[1] = 0x42;
  ExpectInputError(b, "not a C3D file");
}

TEST(C3dBadInput, UnknownProcessor) {
  std::string b = Serialized();
  b[512 + 3] = 90;
  ExpectInputError(b, "processor type 90");
}

TEST(C3dBadInput, FewerLabelsThanPoints) {
  std::string b = Serialized();
  // POINT:LABELS: [6][group][LABELS][offset:2][type][ndims][dim0][dim1]
  const size_t at = b.find("LABELS");
  ASSERT_NE(at, std::string::npos);
  const size_t dim1 = at + 6 + 2 + 1 + 1 + 1;
  ASSERT_EQ(b[dim1], 3);
  b[dim1] = 2;
  ExpectInputError(b, "2 labels for 3 points");
}

// A broken parameter whose name is raw bytes is named by its place, not by the bytes.
TEST(C3dBadInput, AnUnreadableParameterNameIsNotPrinted) {
  std::string b = Serialized();
  // POINT:LABELS: [6][group][LABELS][offset:2][type][ndims]...
  const size_t at = b.find("LABELS");
  ASSERT_NE(at, std::string::npos);
  b.replace(at, 6, "\xff\xfe\x01\x80\x9b[");
  b[at + 6 + 2] = 7;  // a type that does not exist
  try {
    ParseC3d(b, "bad.c3d");
    FAIL() << "no error";
  } catch (const InputError& e) {
    const std::string w = e.what();
    EXPECT_NE(w.find("bad.c3d: a parameter with an unreadable name (byte "), std::string::npos)
        << w;
    EXPECT_NE(w.find("unknown data type 7"), std::string::npos) << w;
    for (const char c : w) EXPECT_TRUE(c >= 0x20 && c < 0x7f) << w;
  }
  b = Serialized();
  b[b.find("LABELS") + 6 + 2] = 7;  // a readable name is named
  ExpectInputError(b, "parameter LABELS: unknown data type 7");
}

TEST(C3dRealFiles, FewerFramesThanDeclaredIsAWarning) {
  const std::string b = Serialized();
  C3dInfo info;
  // Drop the padding and the last 5 frames (3 points x 16 bytes each).
  const size_t data = 512 * 2;
  const MarkerSequence r = ParseC3d(b.substr(0, data + 15 * 3 * 16 + 10), "short.c3d", &info);
  EXPECT_EQ(r.frames(), 15);
  EXPECT_EQ(info.declared_frames, 20);
  ASSERT_FALSE(info.warnings.empty());
  EXPECT_NE(info.warnings[0].find("declares 20 frames but holds 15"), std::string::npos);
}

TEST(C3dRealFiles, HeaderParameterDisagreementFollowsParameters) {
  std::string b = Serialized();
  const float rate = 60.0f;  // header says 60 Hz, POINT:RATE says 120
  std::memcpy(&b[20], &rate, 4);
  C3dInfo info;
  const MarkerSequence r = ParseC3d(b, "mem.c3d", &info);
  EXPECT_EQ(r.rate_hz, 120.0);
  ASSERT_EQ(info.warnings.size(), 1u);
  EXPECT_NE(info.warnings[0].find("rate"), std::string::npos);
}

// A header rate that is no number disagrees with POINT:RATE as 0 and -30 do: a warning
// (and a parameter rate that is no rate falls back to the header's, with a warning).
TEST(C3dRealFiles, AHeaderRateOfNaNWarnsAsZeroDoes) {
  for (const float bad : {0.0f, -30.0f, std::nanf("")}) {
    std::string b = Serialized();
    std::memcpy(&b[20], &bad, 4);
    C3dInfo info;
    const MarkerSequence r = ParseC3d(b, "mem.c3d", &info);
    EXPECT_EQ(r.rate_hz, 120.0);
    ASSERT_EQ(info.warnings.size(), 1u) << bad;
    EXPECT_NE(info.warnings[0].find("header says rate"), std::string::npos) << info.warnings[0];
  }
}

// The real files of three vendors. Expected values come from the independent reader in
// tests/tools/c3d_reference.py and the published ezc3d test suite.
class C3dVendorFile : public ::testing::Test {
 protected:
  MarkerSequence Read(const std::string& name, C3dInfo* info) {
    const std::filesystem::path p = std::filesystem::path(FACESTUDY_SHARED_DIR) / "data/c3d" / name;
    if (!std::filesystem::exists(p)) return {};
    return ReadC3d(p, info);
  }
  void SetUp() override {
    if (!std::filesystem::exists(std::filesystem::path(FACESTUDY_SHARED_DIR) / "data/c3d"))
      GTEST_SKIP() << "../shared/data/c3d not beside the checkout; vendor C3D files not tested";
  }
};

TEST_F(C3dVendorFile, Vicon) {
  C3dInfo info;
  const MarkerSequence s = Read("Vicon.c3d", &info);
  EXPECT_EQ(s.markers(), 51);
  EXPECT_EQ(s.frames(), 580);
  EXPECT_DOUBLE_EQ(s.rate_hz, 100.0);
  EXPECT_EQ(s.labels.front(), "boite:gauche_ext");
  EXPECT_EQ(s.labels.back(), "Daphnee:LATH");
  EXPECT_EQ(info.analog_channels, 38);
  EXPECT_EQ(info.analog_samples_per_frame, 20);
  EXPECT_EQ(CountMissing(s), 305);
  EXPECT_TRUE(info.float_data);
  EXPECT_NEAR((s.at(0, 0) - Eigen::Vector3d(44.162788, -276.861938, 675.696838)).norm(), 0, 1e-4);
  EXPECT_EQ(s.labels[20], "Daphnee:CLAV_ant");
  EXPECT_NEAR((s.at(100, 20) - Eigen::Vector3d(715.999817, 274.220917, 639.994568)).norm(), 0,
              1e-4);
}

TEST_F(C3dVendorFile, Qualisys) {
  C3dInfo info;
  const MarkerSequence s = Read("Qualisys.c3d", &info);
  EXPECT_EQ(s.markers(), 55);
  EXPECT_EQ(s.frames(), 340);
  EXPECT_EQ(s.first_frame, 705);
  EXPECT_DOUBLE_EQ(s.rate_hz, 200.0);
  EXPECT_EQ(s.labels.front(), "L_IAS");
  EXPECT_EQ(s.labels.back(), "R_SAJ");
  EXPECT_EQ(info.analog_channels, 69);
  EXPECT_EQ(info.analog_samples_per_frame, 10);
  EXPECT_EQ(CountMissing(s), 0);
  EXPECT_NEAR((s.at(10, 3) - Eigen::Vector3d(-147.563049, 67.161850, 832.496643)).norm(), 0, 1e-4);
}

TEST_F(C3dVendorFile, OptotrakHoldsFewerFramesThanItDeclares) {
  C3dInfo info;
  const MarkerSequence s = Read("Optotrak.c3d", &info);
  EXPECT_EQ(s.markers(), 54);
  EXPECT_EQ(info.declared_frames, 1149);
  EXPECT_EQ(s.frames(), 29);  // 25,056 bytes of point data / 864 bytes per frame
  EXPECT_DOUBLE_EQ(s.rate_hz, 30.0);
  EXPECT_EQ(s.labels.front(), "Marker_1");
  EXPECT_EQ(s.labels.back(), "Marker_54");
  EXPECT_EQ(CountMissing(s), 59);
  EXPECT_NEAR((s.at(5, 7) - Eigen::Vector3d(151.732376, 317.810089, -381.922760)).norm(), 0, 1e-4);
  ASSERT_EQ(info.warnings.size(), 1u);
}

}  // namespace
}  // namespace facestudy::mocap
