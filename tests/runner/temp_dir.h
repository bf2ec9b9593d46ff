#pragma once
// What the runner's tests share: a folder of their own per test (under the system's
// temporary folder, named after the process and the test, removed afterwards) with a
// helper that writes a file in it, and a small valid protocol.

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "runner/protocol/protocol.h"

namespace facestudy::test {

class TempDir : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("facestudy_runner_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  // Writes `text` to dir_/name and returns that path.
  std::filesystem::path Write(const std::string& name, const std::string& text) {
    std::ofstream(dir_ / name) << text;
    return dir_ / name;
  }
  std::filesystem::path dir_;
};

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
