#include "facestudy/formats/shard_file.h"

#include <limits>

#include "facestudy/common/atomic_output.h"
#include "facestudy/common/input_error.h"
#include "facestudy/formats/json_fields.h"

namespace facestudy::formats {

namespace {

// A whole number of `f` that fits an int.
int WholeNumber(const JsonField& f) {
  const long long v = f.Integer();
  if (v < std::numeric_limits<int>::min() || v > std::numeric_limits<int>::max())
    f.Fail("is out of range");
  return static_cast<int>(v);
}

}  // namespace

ShardFile ReadShardFile(const std::filesystem::path& path) {
  const nlohmann::json j = JsonField::Parse(path);
  const JsonField top(j, path.string(), "");
  if (top.At("format").String() != kShardFormat)
    top.At("format").Fail(std::string("is not \"") + kShardFormat + "\": no shard file");
  ShardFile s;
  s.shard = WholeNumber(top.At("shard"));
  s.of = WholeNumber(top.At("of"));
  s.takes = top.At("takes").Strings();
  if (s.of < 2 || s.shard < 1 || s.shard > s.of)
    throw InputError(path.string(), 0,
                     "names shard " + std::to_string(s.shard) + " of " + std::to_string(s.of));
  return s;
}

std::string FormatShardFile(const ShardFile& s) {
  const nlohmann::json j = {
      {"format", kShardFormat}, {"shard", s.shard}, {"of", s.of}, {"takes", s.takes}};
  return j.dump(2) + "\n";
}

void WriteShardFile(const ShardFile& s, const std::filesystem::path& path) {
  WriteFileAtomically(path, FormatShardFile(s));
}

}  // namespace facestudy::formats
