#pragma once
// The tests' one temporary-folder fixture: a folder of their own per test (under the
// system's temporary folder, named after the process and the test, removed afterwards),
// with a helper that writes a file in it; and TempPath for a single file.

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

namespace facestudy::test {

class TempDir : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    std::string name = std::string(info->test_suite_name()) + "_" + info->name();
    for (char& c : name)
      if (c == '/') c = '_';  // parameterised tests: Suite/Test/0
    dir_ = std::filesystem::temp_directory_path() /
           ("facestudy_" + std::to_string(::getpid()) + "_" + name);
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  // Writes `text` to dir_/name (bytes as given) and returns that path.
  std::filesystem::path Write(const std::string& name, const std::string& text) {
    std::ofstream(dir_ / name, std::ios::binary) << text;
    return dir_ / name;
  }
  std::filesystem::path dir_;
};

// A path for one temporary file, unique to this process: <tmp>/facestudy_<pid>_<name>.
inline std::filesystem::path TempPath(const std::string& name) {
  return std::filesystem::temp_directory_path() /
         ("facestudy_" + std::to_string(::getpid()) + "_" + name);
}

}  // namespace facestudy::test
