#include "runner/store/study_folder.h"

#include <unistd.h>

#include <system_error>

#include "facestudy/common/input_error.h"

namespace facestudy::store {

namespace fs = std::filesystem;

std::unique_ptr<const StudyStore> OpenStudyForReading(const fs::path& dir) {
  if (fs::is_regular_file(dir)) throw InputError(dir.string(), 0, kStudyIsAFolder);
  if (!fs::exists(dir / "study.sqlite")) throw InputError(dir.string(), 0, "has no study.sqlite");
  return std::make_unique<const StudyStore>(dir, Access::kRead);
}

void PrepareWritableStudy(const fs::path& dir) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (!fs::is_directory(dir)) throw InputError(dir.string(), 0, "is not a folder");
  if (::access(dir.c_str(), W_OK | X_OK) != 0)
    throw InputError(dir.string(), 0, "is not writable: the study cannot be stored there");
}

}  // namespace facestudy::store
