#pragma once
// What the runner's tests share beside the temporary-folder fixture (tests/temp_dir.h):
// a small valid protocol, a protocol with stand-in movies, stand-in stimulus sets, and a
// manifest of items with metrics for the simulated observers.

#include <filesystem>
#include <fstream>
#include <string>
#include <utility>

#include <vector>

#include "facestudy/common/input_error.h"
#include "facestudy/formats/stimulus_manifest.h"
#include "runner/protocol/protocol.h"
#include "tests/temp_dir.h"

namespace facestudy::test {

// Four expressions, six blocks, 90 Hz for 30 fps movies.
inline constexpr const char* kProtocol = R"([study]
name = "t"
blocks = 6
seed = 11

[pairs]
expressions = ["A1", "A2", "A3", "A4"]

[display]
refresh_hz = 90
movie_fps = 30
)";

// How ReadProtocol refuses `file`: the line and the message of its InputError, or
// {0, "accepted"} when it reads.
inline std::pair<int, std::string> ProtocolRefusal(const std::filesystem::path& file) {
  try {
    protocol::ReadProtocol(file);
  } catch (const InputError& e) {
    return {e.line(), e.what()};
  }
  return {0, "accepted"};
}

// A protocol read from `file`, its pairs named after its expressions with stand-in
// movies <expression>_A.mp4 and _B.mp4 (nothing is opened).
inline protocol::Protocol ResolvedWithStandIns(const std::filesystem::path& file) {
  protocol::Protocol p = protocol::ReadProtocol(file);
  for (const auto& e : p.expressions) p.pairs.push_back({e, e + "_A.mp4", e + "_B.mp4"});
  return p;
}

// A stimulus set in `dir` with `items` items (I1, I2, ...) in each of `conditions`: a
// schema-2 manifest and empty stand-in movies <item>_<condition>.mp4, each 3 s.
inline void WriteStandInSet(const std::filesystem::path& dir,
                            const std::vector<std::string>& conditions, int items) {
  std::filesystem::create_directories(dir);
  formats::StimulusManifest m;
  m.generator = "test", m.conditions = conditions;
  for (int i = 1; i <= items; ++i) {
    formats::ManifestExpression e;
    e.name = "I" + std::to_string(i), e.duration_s = 3, e.frames = 90;
    for (const auto& c : conditions) {
      e.movies[c] = e.name + "_" + c + ".mp4";
      std::ofstream(dir / e.movies[c]) << "";
    }
    m.expressions.push_back(e);
  }
  formats::WriteStimulusManifest(m, dir / "manifest.json");
}

// What WriteItemsManifest gives each item E<e> (e from 0) beside its movies.
enum class ItemMetrics {
  kNone,       // nothing: the manifest's defaults
  kHeadSpeed,  // head_speed_mm_s 10 (e + 1): 10, 20, 30, ...
  kAll,        // head_speed_mm_s 10 (e mod 3 + 1), duration_s 1.5 + 0.4 e,
               // mesh_difference_mm 0.5 + 0.3 ((5 e) mod 6)
};

// A manifest of `items` items E0, E1, ... with movies <item>_A.mp4 and <item>_B.mp4 (not
// written) and `metrics`, written to dir/manifest.json (dir made when absent). Returns the
// protocol's pairs of those items, in order ({E<e>, E<e>_A.mp4, E<e>_B.mp4}).
inline std::vector<protocol::Pair> WriteItemsManifest(const std::filesystem::path& dir, int items,
                                                      ItemMetrics metrics) {
  formats::StimulusManifest m;
  std::vector<protocol::Pair> pairs;
  for (int e = 0; e < items; ++e) {
    formats::ManifestExpression x;
    x.name = "E" + std::to_string(e);
    x.movies = {{"A", x.name + "_A.mp4"}, {"B", x.name + "_B.mp4"}};
    if (metrics == ItemMetrics::kHeadSpeed) x.head_speed_mm_s = 10.0 * (e + 1);
    if (metrics == ItemMetrics::kAll) {
      x.head_speed_mm_s = 10.0 * (e % 3 + 1), x.duration_s = 1.5 + 0.4 * e;
      x.mesh_difference_mm = 0.5 + 0.3 * ((e * 5) % 6);
    }
    m.expressions.push_back(x);
    pairs.push_back({x.name, x.Movie("A"), x.Movie("B")});
  }
  std::filesystem::create_directories(dir);
  formats::WriteStimulusManifest(m, dir / "manifest.json");
  return pairs;
}

}  // namespace facestudy::test
