// Atomic output: the final name holds the whole new content or the old one, never a part.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "facestudy/common/atomic_output.h"
#include "facestudy/common/input_error.h"
#include "tests/temp_dir.h"

namespace facestudy {
namespace {

namespace fs = std::filesystem;

std::string Read(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

class AtomicOutputTest : public test::TempDir {
 protected:
  size_t Entries() const {
    return static_cast<size_t>(std::distance(fs::directory_iterator(dir_), {}));
  }
};

TEST_F(AtomicOutputTest, AFileIsReplacedWholeOrNotAtAll) {
  WriteFileAtomically(dir_ / "a.txt", "old");
  {
    AtomicFile f(dir_ / "a.txt");
    f.stream() << "new, half";
    EXPECT_EQ(Read(dir_ / "a.txt"), "old");  // not yet
  }                                          // destroyed without Commit: as after an exception
  EXPECT_EQ(Read(dir_ / "a.txt"), "old");
  EXPECT_EQ(Entries(), 1u);  // no temporary left
  WriteFileAtomically(dir_ / "a.txt", "new");
  EXPECT_EQ(Read(dir_ / "a.txt"), "new");
}

TEST_F(AtomicOutputTest, AFolderAppearsOnlyOnCommit) {
  const fs::path out = dir_ / "set";
  try {
    AtomicFolder folder(out);
    WriteFileAtomically(folder.staging() / "part.txt", "x");
    throw std::runtime_error("late failure");
  } catch (const std::runtime_error&) {
  }
  EXPECT_FALSE(fs::exists(out));
  EXPECT_EQ(Entries(), 0u);
  {
    AtomicFolder folder(out);
    WriteFileAtomically(folder.staging() / "whole.txt", "y");
    folder.Commit();
  }
  EXPECT_EQ(Read(out / "whole.txt"), "y");
}

TEST_F(AtomicOutputTest, AnUnwritableFolderIsAnInputError) {
  std::ofstream(dir_ / "file") << "not a folder";
  EXPECT_THROW(WriteFileAtomically(dir_ / "file" / "x.txt", "x"), InputError);
}

}  // namespace
}  // namespace facestudy
