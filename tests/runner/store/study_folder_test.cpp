// The study folder a user names: refused by name as a file, as a folder without
// study.sqlite, or as a folder the process cannot write; opened when it holds a study.
#include "runner/store/study_folder.h"

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <string>

#include "facestudy/common/input_error.h"
#include "runner/store/study_store.h"
#include "tests/temp_dir.h"

namespace facestudy {
namespace {
namespace fs = std::filesystem;

class StudyFolder : public test::TempDir {
 protected:
  // The message of opening `dir` for reading; "" when it opens.
  static std::string ReadRefusal(const fs::path& dir) {
    try {
      store::OpenStudyForReading(dir);
    } catch (const InputError& e) {
      EXPECT_EQ(e.file(), dir.string());
      return e.what();
    }
    return "";
  }
};

TEST_F(StudyFolder, AFileIsRefusedAsNotAFolder) {
  const fs::path file = Write("study.sqlite", "SQLite format 3");
  EXPECT_EQ(ReadRefusal(file), file.string() + ": " + store::kStudyIsAFolder);
}

TEST_F(StudyFolder, AFolderWithoutADatabaseIsRefusedAndLeftEmpty) {
  EXPECT_EQ(ReadRefusal(dir_), dir_.string() + ": has no study.sqlite");
  EXPECT_EQ(ReadRefusal(dir_ / "absent"), (dir_ / "absent").string() + ": has no study.sqlite");
  EXPECT_TRUE(fs::is_empty(dir_));  // a reader writes nothing
}

TEST_F(StudyFolder, AStoredStudyOpensForReading) {
  { store::StudyStore(dir_).SetStudyValue("name", "folder test"); }
  const auto s = store::OpenStudyForReading(dir_);
  ASSERT_NE(s, nullptr);
  EXPECT_EQ(s->StudyValue("name"), "folder test");
}

TEST_F(StudyFolder, AWritableStudyIsMadeWithItsParents) {
  const fs::path study = dir_ / "a" / "b";
  store::PrepareWritableStudy(study);
  EXPECT_TRUE(fs::is_directory(study));
  store::PrepareWritableStudy(study);  // again: nothing to do
}

TEST_F(StudyFolder, AFileOrAReadOnlyFolderIsNoWritableStudy) {
  const fs::path file = Write("plain", "x");
  try {
    store::PrepareWritableStudy(file);
    ADD_FAILURE() << "a file accepted as a study folder";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), file.string() + ": is not a folder");
  }
  const fs::path locked = dir_ / "locked";
  fs::create_directories(locked);
  ::chmod(locked.c_str(), 0500);
  const std::string want = locked.string() + ": is not writable: the study cannot be stored there";
  // The message PrepareWritableStudy gives for `locked` ("" when it accepts it).
  auto message = [&]() -> std::string {
    try {
      store::PrepareWritableStudy(locked);
    } catch (const InputError& e) {
      return e.what();
    }
    return "";
  };
  if (::geteuid() != 0) {
    EXPECT_EQ(message(), want);
  } else {
    // Root may write in any folder: the check runs as user nobody in a child process.
    const pid_t child = ::fork();
    ASSERT_GE(child, 0);
    if (child == 0) {
      if (::setgid(65534) != 0 || ::setuid(65534) != 0) ::_exit(3);
      ::_exit(message() == want ? 0 : 1);
    }
    int status = 0;
    ::waitpid(child, &status, 0);
    ASSERT_TRUE(WIFEXITED(status));
    EXPECT_EQ(WEXITSTATUS(status), 0) << "as nobody, the read-only folder was not refused with: " << want;
  }
  ::chmod(locked.c_str(), 0700);
}

}  // namespace
}  // namespace facestudy
