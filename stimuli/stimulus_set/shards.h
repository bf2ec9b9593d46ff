#pragma once
// A stimulus set rendered in shares ("shards") on several machines and merged into the
// set one machine renders, byte for byte.
//
// Shard K of N (1 <= K <= N <= takes) renders the takes whose index in the sorted take
// list is K - 1 modulo N, every technique of each, into a folder of its own:
//   shard.json          {"format": "facestudy stimulus shard", "shard": K, "of": N,
//                        "takes": [every take of the set, relative to the takes folder]}
//   manifest.part.json  the manifest of its takes only (not a stimulus set: nothing reads
//                       a shard folder as one, as it has no manifest.json)
//   the movies, weights, glTF and pictures of its takes, and the contact sheet (and,
//   written by `facestudy stimuli`, the Figure 5 picture of its share's item)
// `facestudy stimuli merge` checks that the shards are of one set (the same take list, N
// and manifest header, each K once, each take in its own shard, the same contact sheet)
// and writes the set: every shard's files, the contact sheet once, the Figure 5 picture of
// the whole set's item only (Figure5Picture of the merged manifest), and the manifest
// with the expressions in take order. shard.json is formats/shard_file.h's.

#include <filesystem>
#include <string>
#include <vector>

namespace facestudy::stimulus_set {

inline constexpr const char* kShardFile = "shard.json";
inline constexpr const char* kShardManifest = "manifest.part.json";

struct ShardSpec {
  int index = 1, count = 1;  // K of N; count 1: the whole set, no shard files
  bool active() const { return count > 1; }
};

// "K/N" (1 <= K <= N <= 10000); InputError(OptionField("shard"), 0, ...) otherwise.
ShardSpec ParseShard(const std::string& text);

// Whether take `k` (0-based, of the sorted take list) belongs to `shard`.
inline bool InShard(const ShardSpec& shard, size_t k) {
  return static_cast<int>(k % static_cast<size_t>(shard.count)) == shard.index - 1;
}

// Writes shard.json into `dir` (formats::WriteShardFile; `takes`: the whole set's,
// relative to the takes folder).
void WriteShardFile(const std::filesystem::path& dir, const ShardSpec& shard,
                    const std::vector<std::string>& takes);

struct MergeSummary {
  int shards = 0, expressions = 0, files = 0;
};

// Merges the shard folders into the stimulus set `out` (replacing an earlier set only,
// atomically). Throws InputError naming the shard folder and what does not fit.
MergeSummary MergeShards(const std::vector<std::filesystem::path>& shards,
                         const std::filesystem::path& out);

}  // namespace facestudy::stimulus_set
