#pragma once
// What the runner's tests share beside the temporary-folder fixture (tests/temp_dir.h):
// a small valid protocol, and a protocol with stand-in movies.

#include <filesystem>
#include <fstream>
#include <string>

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

// A protocol read from `file`, its pairs named after its expressions with stand-in
// movies <expression>_A.mp4 and _B.mp4 (nothing is opened).
inline protocol::Protocol ResolvedWithStandIns(const std::filesystem::path& file) {
  protocol::Protocol p = protocol::ReadProtocol(file);
  for (const auto& e : p.expressions) p.pairs.push_back({e, e + "_A.mp4", e + "_B.mp4"});
  return p;
}

}  // namespace facestudy::test
