#include "stimuli/stimulus_set/shards.h"

#include <algorithm>
#include <charconv>
#include <fstream>
#include <iterator>
#include <map>
#include <set>

#include "facestudy/common/option_field.h"
#include "facestudy/common/atomic_output.h"
#include "facestudy/common/input_error.h"
#include "facestudy/formats/shard_file.h"
#include "facestudy/formats/stimulus_manifest.h"
#include "stimuli/stimulus_set/stimulus_set.h"

namespace facestudy::stimulus_set {

namespace fs = std::filesystem;

namespace {

struct Shard {
  fs::path dir;
  ShardSpec spec;
  std::vector<std::string> takes;
  formats::StimulusManifest manifest;
};

Shard ReadShard(const fs::path& dir) {
  if (!fs::is_regular_file(dir / kShardFile))
    throw InputError(dir.string(), 0,
                     std::string("is not a stimulus shard (no ") + kShardFile +
                         "; facestudy stimuli ... --shard K/N writes one)");
  const formats::ShardFile file = formats::ReadShardFile(dir / kShardFile);
  Shard s;
  s.dir = dir;
  s.spec.index = file.shard, s.spec.count = file.of;
  s.takes = file.takes;
  s.manifest = formats::ReadStimulusManifest(dir / kShardManifest);
  return s;
}

std::string Bytes(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// Checks the shards against the first: one set, each K once, each take in its own shard.
void CheckShards(std::vector<Shard>& shards) {
  const Shard& first = shards.front();
  std::map<int, fs::path> seen;
  for (const Shard& s : shards) {
    const std::string where = s.dir.string();
    if (s.spec.count != first.spec.count || s.takes != first.takes)
      throw InputError(where, 0,
                       "is a shard of another set than " + first.dir.string() +
                           " (its take list or shard count differs)");
    if (formats::StimulusSettingsText(s.manifest) != formats::StimulusSettingsText(first.manifest))
      throw InputError(where, 0,
                       "was rendered with other settings than " + first.dir.string() +
                           " (generator, renderer, size, rate, conditions or eyes differ: "
                           "merged, it would not be the set one machine renders)");
    if (!seen.emplace(s.spec.index, s.dir).second)
      throw InputError(where, 0,
                       "is shard " + std::to_string(s.spec.index) + " again (also " +
                           seen[s.spec.index].string() + ")");
    for (const auto& e : s.manifest.expressions) {
      const auto at = std::find(s.takes.begin(), s.takes.end(), e.take);
      if (at == s.takes.end() || !InShard(s.spec, static_cast<size_t>(at - s.takes.begin())))
        throw InputError(where, 0, "holds take '" + e.take + "', which is not its share");
    }
  }
  std::set<std::string> held;
  for (const Shard& s : shards)
    for (const auto& e : s.manifest.expressions) held.insert(e.take);
  for (size_t k = 0; k < first.takes.size(); ++k) {
    const int owner = static_cast<int>(k % static_cast<size_t>(first.spec.count)) + 1;
    if (!held.count(first.takes[k]) && seen.count(owner))
      throw InputError(seen[owner].string(), 0,
                       "lacks take '" + first.takes[k] + "' of its share (an incomplete shard)");
  }
  for (int k = 1; k <= first.spec.count; ++k)
    if (!seen.count(k))
      throw InputError(first.dir.string(), 0,
                       "shard " + std::to_string(k) + " of " + std::to_string(first.spec.count) +
                           " is missing from the merge");
  const std::string sheet = Bytes(first.dir / "pictures" / "contact_sheet.png");
  for (const Shard& s : shards)
    if (Bytes(s.dir / "pictures" / "contact_sheet.png") != sheet)
      throw InputError(s.dir.string(), 0,
                       "has another contact sheet than " + first.dir.string() +
                           " (the scan face or its rendering differs)");
}

}  // namespace

ShardSpec ParseShard(const std::string& text) {
  ShardSpec s;
  const size_t slash = text.find('/');
  auto number = [&](const std::string& part, int* v) {
    const auto [end, ec] = std::from_chars(part.data(), part.data() + part.size(), *v);
    return ec == std::errc() && end == part.data() + part.size();
  };
  if (slash == std::string::npos || !number(text.substr(0, slash), &s.index) ||
      !number(text.substr(slash + 1), &s.count) || s.count < 1 || s.count > 10000 || s.index < 1 ||
      s.index > s.count)
    throw InputError(OptionField("shard"), 0, "'" + text + "' is not K/N with 1 <= K <= N <= 10000");
  return s;
}

void WriteShardFile(const fs::path& dir, const ShardSpec& shard,
                    const std::vector<std::string>& takes) {
  formats::WriteShardFile({shard.index, shard.count, takes}, dir / kShardFile);
}

MergeSummary MergeShards(const std::vector<fs::path>& dirs, const fs::path& out) {
  if (dirs.empty()) throw InputError("stimuli merge", 0, "needs the shard folders to merge");
  std::vector<Shard> shards;
  for (const fs::path& d : dirs) shards.push_back(ReadShard(d));
  CheckShards(shards);
  MergeSummary sum;
  sum.shards = static_cast<int>(shards.size());
  formats::StimulusManifest merged = shards.front().manifest;
  merged.expressions.clear();
  for (const Shard& s : shards)
    merged.expressions.insert(merged.expressions.end(), s.manifest.expressions.begin(),
                              s.manifest.expressions.end());
  const std::vector<std::string>& takes = shards.front().takes;
  auto rank = [&](const formats::ManifestExpression& e) {
    return std::find(takes.begin(), takes.end(), e.take) - takes.begin();
  };
  std::stable_sort(merged.expressions.begin(), merged.expressions.end(),
                   [&](const auto& x, const auto& y) { return rank(x) < rank(y); });
  // Each shard drew the figure of its own share's Figure 5 item; the set keeps the one of
  // the whole set's item (the stillest head of all is the stillest of its own shard).
  const fs::path figure = Figure5Picture(merged);
  AtomicFolder folder(out, "manifest.json");
  const fs::path root = folder.staging();
  for (const Shard& s : shards) {
    const fs::path own_figure = Figure5Picture(s.manifest);
    for (const auto& e : fs::recursive_directory_iterator(s.dir)) {
      const fs::path rel = fs::relative(e.path(), s.dir);
      if (!e.is_regular_file() || rel == kShardFile || rel == kShardManifest) continue;
      if (rel == own_figure && rel != figure) continue;
      if (fs::exists(root / rel)) {
        if (rel == fs::path("pictures") / "contact_sheet.png") continue;  // checked equal
        throw InputError(s.dir.string(), 0, "holds " + rel.string() + ", as another shard does");
      }
      fs::create_directories((root / rel).parent_path());
      fs::copy_file(e.path(), root / rel);
      ++sum.files;
    }
  }
  sum.expressions = static_cast<int>(merged.expressions.size());
  formats::WriteStimulusManifest(merged, root / "manifest.json");
  folder.Commit();
  return sum;
}

}  // namespace facestudy::stimulus_set
