// shard.json (facestudy/formats/shard_file.h): the bytes `stimuli --shard` has always
// written, a write-then-read round trip, and a file that is no shard file refused with
// the file and the key named.

#include "facestudy/formats/shard_file.h"

#include <gtest/gtest.h>

#include <fstream>
#include <iterator>

#include "facestudy/common/input_error.h"
#include "tests/temp_dir.h"

namespace facestudy::formats {
namespace {

using ShardFileTest = test::TempDir;

TEST_F(ShardFileTest, WritesTheSortedIndentedTextAndReadsItBack) {
  const ShardFile s{2, 3, {"a.c3d", "sub/b.trc"}};
  EXPECT_EQ(FormatShardFile(s),
            "{\n"
            "  \"format\": \"facestudy stimulus shard\",\n"
            "  \"of\": 3,\n"
            "  \"shard\": 2,\n"
            "  \"takes\": [\n"
            "    \"a.c3d\",\n"
            "    \"sub/b.trc\"\n"
            "  ]\n"
            "}\n");
  WriteShardFile(s, dir_ / "shard.json");
  std::ifstream in(dir_ / "shard.json", std::ios::binary);
  EXPECT_EQ(std::string(std::istreambuf_iterator<char>(in), {}), FormatShardFile(s));
  const ShardFile r = ReadShardFile(dir_ / "shard.json");
  EXPECT_EQ(r.shard, 2);
  EXPECT_EQ(r.of, 3);
  EXPECT_EQ(r.takes, s.takes);
}

TEST_F(ShardFileTest, ABrokenFileIsNamedWithItsKey) {
  auto error = [&](const std::string& text) {
    const auto path = Write("shard.json", text);
    try {
      ReadShardFile(path);
    } catch (const InputError& e) {
      return std::string(e.what()).substr(path.string().size());
    }
    return std::string("no error");
  };
  EXPECT_EQ(error(R"({"format": "facestudy stimulus shard", "shard": 1, "takes": []})"),
            ": of: is missing");
  EXPECT_EQ(error(R"({"format": "facestudy stimulus shard", "shard": 1.5, "of": 2, "takes": []})"),
            ": shard: is a number, not an integer");
  EXPECT_EQ(error(R"({"format": "facestudy stimulus shard", "shard": 1, "of": 2, "takes": [3]})"),
            ": takes[0]: is a number, not a string");
  EXPECT_EQ(error(R"({"format": "a stimulus set", "shard": 1, "of": 2, "takes": []})"),
            ": format: is not \"facestudy stimulus shard\": no shard file");
  EXPECT_EQ(error(R"({"format": "facestudy stimulus shard", "shard": 3, "of": 2, "takes": []})"),
            ": names shard 3 of 2");
  EXPECT_EQ(error(R"({"format": "facestudy stimulus shard", "shard": 1, "of": 1, "takes": []})"),
            ": names shard 1 of 1");
  EXPECT_NE(error("{\"format\": ").find("is not valid JSON"), std::string::npos);
}

}  // namespace
}  // namespace facestudy::formats
