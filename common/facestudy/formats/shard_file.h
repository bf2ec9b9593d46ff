#pragma once
// shard.json of a stimulus-set shard (stimuli/stimulus_set/shards.h): what `facestudy
// stimuli --shard K/N` writes beside the shard's manifest.part.json and what `facestudy
// stimuli merge` reads. The one reader and writer of the format.
//
// Layout (keys in alphabetical order, as written; 2-space indented, '\n' at the end):
//   { "format": "facestudy stimulus shard", "of": N, "shard": K,
//     "takes": [every take of the whole set, relative to the takes folder, in the set's
//               order] }
// with 2 <= N and 1 <= K <= N (a set of one shard is written as a stimulus set, not as a
// shard). Errors name the file and the key.

#include <filesystem>
#include <string>
#include <vector>

namespace facestudy::formats {

// The value of "format" that marks a shard file.
inline constexpr const char* kShardFormat = "facestudy stimulus shard";

struct ShardFile {
  int shard = 1, of = 1;           // K of N, 1-based
  std::vector<std::string> takes;  // the whole set's takes, relative to the takes folder
};

// Throws InputError(path, 0, ..., key) for a missing or invalid file, a "format" other
// than kShardFormat, a missing key, "shard" or "of" not a whole number, or K and N out of
// 1 <= K <= N, 2 <= N.
ShardFile ReadShardFile(const std::filesystem::path& path);

// The text of `s` as shard.json holds it.
std::string FormatShardFile(const ShardFile& s);

// Writes FormatShardFile(s) to `path` atomically.
void WriteShardFile(const ShardFile& s, const std::filesystem::path& path);

}  // namespace facestudy::formats
