#include "runner/store/opened_study.h"

#include <exception>
#include <fstream>

namespace facestudy::store {

namespace fs = std::filesystem;

namespace {

// The outermost of `p` and its parents that does not exist ("" when `p` exists).
fs::path FirstMissing(const fs::path& p) {
  fs::path missing;
  std::error_code ec;
  for (fs::path q = fs::absolute(p); !q.empty() && !fs::exists(q, ec); q = q.parent_path()) {
    missing = q;
    if (q == q.parent_path()) break;
  }
  return missing;
}

}  // namespace

OpenedStudy::OpenedStudy(const fs::path& study, bool keep_answers)
    : study_(fs::absolute(study)),
      db_(study_ / "study.sqlite"),
      first_new_(FirstMissing(study)),
      empty_db_(fs::is_regular_file(db_) && fs::file_size(db_) == 0),
      new_db_(!fs::exists(db_) || empty_db_),
      keep_answers_(keep_answers),
      exceptions_(std::uncaught_exceptions()) {
  try {
    store_.emplace(study);
  } catch (...) {
    PutBack();
    throw;
  }
}

OpenedStudy::~OpenedStudy() {
  if (!new_db_) return;
  try {
    if (keep_answers_ && store_->ResponseCount() > 0) return;  // a participant's answers
    if (std::uncaught_exceptions() == exceptions_ && !store_->Participants().empty())
      return;      // a study, made as asked
  } catch (...) {  // unreadable: it is ours, and put back
  }
  PutBack();
}

void OpenedStudy::PutBack() {
  store_.reset();
  if (!new_db_) return;
  std::error_code ec;
  for (const char* suffix : {"", "-wal", "-shm", "-journal"}) fs::remove(db_.string() + suffix, ec);
  if (empty_db_) std::ofstream(db_, std::ios::binary).close();
  if (first_new_.empty()) return;
  // The folders the store created, innermost first, while they are empty.
  for (fs::path q = study_; fs::is_directory(q, ec) && fs::is_empty(q, ec); q = q.parent_path()) {
    fs::remove(q, ec);
    if (q == first_new_) break;
  }
}

}  // namespace facestudy::store
