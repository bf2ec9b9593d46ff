// NumPy .npy files (facestudy/formats/npy.h): write-then-read round trips in float32 and
// float64, version 1.0 and 2.0 files whose bytes the test writes by hand (little- and
// big-endian, C and Fortran order), and each bad input refused in one line that says what
// the file holds. A file NumPy itself writes is read where python3 has numpy.

#include "facestudy/formats/npy.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <limits>

#include "facestudy/common/input_error.h"
#include "facestudy/common/text_fields.h"
#include "tests/temp_dir.h"

namespace facestudy::formats {
namespace {

using NpyTest = test::TempDir;

// A .npy by hand: magic, version major.0, the header length (u16 for 1, u32 for 2) and
// `header` as given (no padding: NumPy reads unpadded headers too), then `data`.
std::string HandNpy(int major, const std::string& header, const std::string& data) {
  std::string s = "\x93NUMPY";
  s += static_cast<char>(major);
  s += '\0';
  const int len_bytes = major == 1 ? 2 : 4;
  for (int k = 0; k < len_bytes; ++k) s += static_cast<char>((header.size() >> (8 * k)) & 0xff);
  return s + header + data;
}

std::string LittleDoubles(std::initializer_list<double> v) {
  std::string s;
  for (const double x : v) s.append(reinterpret_cast<const char*>(&x), 8);
  return s;
}

std::string BigFloats(std::initializer_list<float> v) {
  std::string s;
  for (const float x : v) {
    char b[4];
    std::memcpy(b, &x, 4);
    for (int k = 3; k >= 0; --k) s += b[k];
  }
  return s;
}

std::string ProblemOf(const std::string& bytes) {
  try {
    ParseNpy(bytes, "seq.npy");
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos);
    return e.what();
  }
  return "(accepted)";
}

TEST(Npy, Float64RoundTripIsExactAndPaddedAsNumPyWritesIt) {
  const NpyArray a{{2, 3}, {1.0, -2.5, 1e-300, 3.141592653589793, 0.1, 7e12}};
  const std::string bytes = FormatNpy(a, NpyFloat::kFloat64);
  EXPECT_EQ(bytes.substr(0, 8), std::string("\x93NUMPY\x01\x00", 8));
  const size_t header_len =
      static_cast<unsigned char>(bytes[8]) + 256u * static_cast<unsigned char>(bytes[9]);
  EXPECT_EQ((10 + header_len) % 64, 0u);
  EXPECT_EQ(bytes.substr(10, 59), "{'descr': '<f8', 'fortran_order': False, 'shape': (2, 3), }");
  EXPECT_EQ(bytes[10 + header_len - 1], '\n');
  EXPECT_EQ(bytes.size(), 10 + header_len + 6 * 8);
  const NpyArray b = ParseNpy(bytes, "a.npy");
  EXPECT_EQ(b.shape, a.shape);
  EXPECT_EQ(b.values, a.values);
}

TEST(Npy, Float32RoundTripRoundsToNearestFloat) {
  const NpyArray a{{4}, {0.1, -1e-3, 12345.678, 0}};
  const std::string bytes = FormatNpy(a, NpyFloat::kFloat32);
  EXPECT_NE(bytes.find("'descr': '<f4'"), std::string::npos);
  EXPECT_NE(bytes.find("'shape': (4,)"), std::string::npos);
  const NpyArray b = ParseNpy(bytes, "a.npy");
  ASSERT_EQ(b.values.size(), 4u);
  for (size_t i = 0; i < 4; ++i)
    EXPECT_EQ(b.values[i], static_cast<double>(static_cast<float>(a.values[i])));
  EXPECT_NE(b.values[0], 0.1);  // float32, not double
}

TEST(Npy, ReadsAHandWrittenVersion1File) {
  const NpyArray a =
      ParseNpy(HandNpy(1, "{'descr': '<f8', 'fortran_order': False, 'shape': (3,), }\n",
                       LittleDoubles({1.5, -2, 40})),
               "v1.npy");
  EXPECT_EQ(a.shape, (std::vector<int64_t>{3}));
  EXPECT_EQ(a.values, (std::vector<double>{1.5, -2, 40}));
}

TEST(Npy, ReadsAHandWrittenVersion2BigEndianFile) {
  // Keys in another order, double quotes, Python 2's 2L: all valid literals.
  const NpyArray a =
      ParseNpy(HandNpy(2, "{\"shape\": (2L, 2), 'fortran_order': False, 'descr': '>f4'}",
                       BigFloats({1, 2, -3.25f, 1e-3f})),
               "v2.npy");
  EXPECT_EQ(a.shape, (std::vector<int64_t>{2, 2}));
  EXPECT_EQ(a.values, (std::vector<double>{1, 2, -3.25, static_cast<double>(1e-3f)}));
}

TEST(Npy, FortranOrderIsPutIntoCOrder) {
  // A (2, 3) array [[0, 1, 2], [10, 11, 12]] stored column after column.
  const NpyArray a =
      ParseNpy(HandNpy(1, "{'descr': '<f8', 'fortran_order': True, 'shape': (2, 3), }",
                       LittleDoubles({0, 10, 1, 11, 2, 12})),
               "f.npy");
  EXPECT_EQ(a.values, (std::vector<double>{0, 1, 2, 10, 11, 12}));
}

TEST(Npy, TruncatedDataSaysHowManyBytesItNeedsAndHas) {
  std::string bytes = FormatNpy(NpyArray{{2, 3}, {1, 2, 3, 4, 5, 6}}, NpyFloat::kFloat32);
  bytes.resize(bytes.size() - 4);
  const std::string p = ProblemOf(bytes);
  EXPECT_NE(p.find("seq.npy: byte "), std::string::npos) << p;
  EXPECT_NE(p.find("is truncated: shape (2, 3) of float32 needs 24 bytes of data, the file has 20"),
            std::string::npos)
      << p;
  // An absurd shape does not wrap around into a small byte count.
  EXPECT_NE(ProblemOf(HandNpy(1,
                              "{'descr': '<f8', 'fortran_order': False, 'shape': "
                              "(999999999999999, 999999999999999), }",
                              ""))
                .find("more than 2147483648 (2^31) values; at most that many are read"),
            std::string::npos);
}

TEST(Npy, SizesAreCheckedIntegersAndCappedAt2To31Values) {
  const auto shaped = [](const std::string& shape, const char* order = "False") {
    return HandNpy(
        1,
        "{'descr': '<f8', 'fortran_order': " + std::string(order) + ", 'shape': " + shape + ", }",
        "");
  };
  // 2^31 values are read (here: the data they need is named), one more is refused.
  EXPECT_NE(ProblemOf(shaped("(2147483648,)")).find("needs 17179869184 bytes of data"),
            std::string::npos);
  EXPECT_NE(ProblemOf(shaped("(2147483649,)")).find("byte 10: has shape (2147483649,), more than"),
            std::string::npos)
      << ProblemOf(shaped("(2147483649,)"));
  EXPECT_NE(ProblemOf(shaped("(65536, 65536, 2)")).find("more than 2147483648"), std::string::npos);
  // A zero dimension holds no values whatever the others, in either storage order.
  for (const char* order : {"False", "True"}) {
    const NpyArray a =
        ParseNpy(shaped("(0, 999999999999999, 999999999999999, 999999999999999)", order), "z.npy");
    EXPECT_TRUE(a.values.empty());
    EXPECT_EQ(a.shape.size(), 4u);
    EXPECT_EQ(a.element_count(), 0);
  }
  EXPECT_EQ(NpyElementCount({999999999999999, 999999999999999, 0}), 0);
  EXPECT_EQ(NpyElementCount({}), 1);
  EXPECT_EQ(NpyElementCount({3037000499, 3037000499}), 9223372030926249001);
  EXPECT_EQ(NpyElementCount({3037000500, 3037000500}), -1);  // past INT64_MAX
  // At most 64 dimensions, NumPy's own limit.
  std::string ones64 = "(1";
  for (int k = 1; k < 64; ++k) ones64 += ", 1";
  EXPECT_EQ(
      ParseNpy(HandNpy(1, "{'descr': '<f8', 'fortran_order': False, 'shape': " + ones64 + "), }",
                       LittleDoubles({7})),
               "o.npy")
          .values,
      std::vector<double>{7});
  EXPECT_NE(ProblemOf(shaped(ones64 + ", 1)")).find("'shape' has more than 64 dimensions"),
            std::string::npos);
}

TEST(Npy, ADtypeOtherThanFloat32Or64IsNamed) {
  const auto with = [](const std::string& descr) {
    return ProblemOf(HandNpy(
        1, "{'descr': '" + descr + "', 'fortran_order': False, 'shape': (1,), }", "12345678"));
  };
  EXPECT_NE(with("<i4").find("holds integers ('<i4'); float32 or float64 ('<f4' or '<f8') is read"),
            std::string::npos)
      << with("<i4");
  EXPECT_NE(with("<i8").find("integers ('<i8')"), std::string::npos);
  EXPECT_NE(with("|O").find("holds Python objects ('|O')"), std::string::npos);
  EXPECT_NE(with("<f2").find("holds float16 values ('<f2')"), std::string::npos);
  EXPECT_NE(with("<f16").find("holds float128 values ('<f16')"), std::string::npos);
  // A size of many digits is named as it is, not multiplied into an int that overflows.
  EXPECT_NE(with("<f999999999").find("holds floats of an unknown size ('<f999999999')"),
            std::string::npos);
  EXPECT_NE(with("<f").find("holds floats of an unknown size ('<f')"), std::string::npos);
  EXPECT_NE(with("|f4").find("one-byte types"), std::string::npos);
  EXPECT_NE(
      ProblemOf(
          HandNpy(1, "{'descr': [('x', '<f4')], 'fortran_order': False, 'shape': (1,), }", "1234"))
          .find("structured array"),
      std::string::npos);
}

TEST(Npy, NaNAndInfinityAreRefusedAtTheirIndex) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  const std::string with_nan =
      FormatNpy(NpyArray{{2, 3}, {0, 1, 2, 3, nan, inf}}, NpyFloat::kFloat32);
  EXPECT_NE(
      ProblemOf(with_nan).find("holds NaN at index (1, 1); every value must be a finite number"),
      std::string::npos)
      << ProblemOf(with_nan);
  EXPECT_NE(ProblemOf(FormatNpy(NpyArray{{3}, {0, -inf, 1}}, NpyFloat::kFloat64))
                .find("holds an infinity at index (1,)"),
            std::string::npos);
  // Left to the caller when it asks to word the place itself.
  const NpyArray a = ParseNpy(with_nan, "seq.npy", {.require_finite = false});
  EXPECT_EQ(FirstNonFinite(a), 4);
  EXPECT_TRUE(std::isinf(a.values[5]));
}

TEST(Npy, NotANpyAndMalformedHeadersAreRefused) {
  EXPECT_NE(ProblemOf("PK\x03\x04 a zip").find("seq.npy: byte 0: is not a NumPy .npy file"),
            std::string::npos);
  EXPECT_NE(ProblemOf("").find("is not a NumPy .npy file"), std::string::npos);
  EXPECT_NE(ProblemOf(std::string("\x93NUMPY\x04\x00\x00\x00", 10)).find("version 4.0"),
            std::string::npos);
  const std::string d8 = LittleDoubles({1});
  EXPECT_NE(ProblemOf(HandNpy(1, "{'descr': '<f8', 'fortran_order': False, }", d8))
                .find("header lacks the key 'shape'"),
            std::string::npos);
  EXPECT_NE(ProblemOf(HandNpy(1, "{'descr': '<f8', 'fortran_order': False, 'shape': (x,), }", d8))
                .find("'shape' holds something that is not a whole number"),
            std::string::npos);
  EXPECT_NE(ProblemOf(HandNpy(1, "{'descr': '<f8', 'fortran_order': no, 'shape': (1,), }", d8))
                .find("neither True nor False"),
            std::string::npos);
  EXPECT_NE(
      ProblemOf(HandNpy(1, "{'descr': '<f8', 'fortran_order': False, 'shape': (1,), 'x': 1}", d8))
          .find("has the key 'x'"),
      std::string::npos);
  // A header length past the end of the file, and bytes after the data.
  std::string cut = HandNpy(1, "{'descr': '<f8', 'fortran_order': False, 'shape': (1,), }", "");
  EXPECT_NE(ProblemOf(cut.substr(0, 30)).find("runs past the end of the file"), std::string::npos);
  EXPECT_NE(ProblemOf(cut + d8 + "xx").find("has 2 bytes after the data that shape (1,)"),
            std::string::npos);
}

TEST(Npy, ShapeAndIndexTextAsNumPyPrintsThem) {
  EXPECT_EQ(NpyShapeText({}), "()");
  EXPECT_EQ(NpyShapeText({5}), "(5,)");
  EXPECT_EQ(NpyShapeText({10, 5023, 3}), "(10, 5023, 3)");
  EXPECT_EQ(NpyIndexText({10, 5023, 3}, 2 * 5023 * 3 + 17 * 3 + 1), "(2, 17, 1)");
  const NpyArray scalar{{}, {4}};
  EXPECT_EQ(scalar.element_count(), 1);
}

TEST_F(NpyTest, WriteNpyWritesAtomicallyAndReadNpyReadsIt) {
  const NpyArray a{{1, 2, 3}, {1, 2, 3, 4, 5, 6}};
  WriteNpy(dir_ / "seq.npy", a, NpyFloat::kFloat64);
  EXPECT_EQ(ReadNpy(dir_ / "seq.npy").values, a.values);
  int files = 0;
  for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator(dir_)) ++files;
  EXPECT_EQ(files, 1);  // no temporary left behind
  EXPECT_THROW(ReadNpy(dir_ / "missing.npy"), InputError);
}

TEST_F(NpyTest, ReadsAFileNumPyWrites) {
  // Debian's python3, where python3-numpy installs (scripts/setup-debian.sh), before any
  // other python3 on the PATH.
  const std::string python =
      std::filesystem::exists("/usr/bin/python3") ? "/usr/bin/python3" : "python3";
  if (std::system((python + " -c 'import numpy' >/dev/null 2>&1").c_str()) != 0)
    GTEST_SKIP() << "python3 with numpy is not installed (Debian's python3-numpy)";
  const std::string script =
      "import numpy as n; a = n.arange(24, dtype='<f4').reshape(2, 4, 3) / 8; "
      "n.save('" +
      (dir_ / "a.npy").string() +
      "', a); "
      "n.save('" +
      (dir_ / "f.npy").string() + "', n.asfortranarray(a.astype('>f8')))";
  ASSERT_EQ(std::system((python + " -c \"" + script + "\"").c_str()), 0);
  for (const char* f : {"a.npy", "f.npy"}) {
    const NpyArray a = ReadNpy(dir_ / f);
    EXPECT_EQ(a.shape, (std::vector<int64_t>{2, 4, 3})) << f;
    ASSERT_EQ(a.values.size(), 24u);
    for (int i = 0; i < 24; ++i) EXPECT_EQ(a.values[static_cast<size_t>(i)], i / 8.0) << f;
  }
}

}  // namespace
}  // namespace facestudy::formats
