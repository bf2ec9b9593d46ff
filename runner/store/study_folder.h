#pragma once
// The study folder as a user names it (--study DIR): the checks every command that reads
// or writes a study makes of the folder before the store opens, with one message each.

#include <filesystem>
#include <memory>

#include "runner/store/study_store.h"

namespace facestudy::store {

// The study in folder `dir`, opened for reading (StudyStore(dir, Access::kRead): its own
// checks of study.sqlite follow). Throws InputError "<dir>: is a file, not a study folder
// ..." (kStudyIsAFolder) when `dir` is a file, and "<dir>: has no study.sqlite" when the
// folder (or `dir` itself) does not hold one. Never writes.
std::unique_ptr<const StudyStore> OpenStudyForReading(const std::filesystem::path& dir);

// Folder `dir` made ready to hold a study: created with its parents when absent. Throws
// InputError "<dir>: is not a folder" when it is something else, and "<dir>: is not
// writable: the study cannot be stored there" when this process may not create files in it.
void PrepareWritableStudy(const std::filesystem::path& dir);

}  // namespace facestudy::store
