#pragma once
// OpenedStudy: the study store of a writing command (simulate, run), which puts a study
// it created back as it was when the command fails or stores no participant, so that a
// full disk, a display that does not open or a movie that stops decoding leaves nothing
// half-written.

#include <filesystem>
#include <optional>

#include "runner/store/study_store.h"

namespace facestudy::store {

// A study this object created (the database, with its folder and any parents, or the
// schema given to an empty, 0-byte study.sqlite) is put back as it was, removed or empty
// again, when the object is destroyed by an exception (a full disk, a movie that stops
// decoding) or with no participant stored (no display, a monitor that does not exist):
// a study that did not exist before does not exist after. A study that existed is left
// to SQLite's transactions: every committed trial kept, the failed one rolled back, the
// file intact. With `keep_answers` (a real participant's session: `run`), a new study
// that holds any answered trial is kept whatever happened after it: answers are data.
// Non-copyable; opens the store for writing (StudyStore's checks, its InputErrors) and,
// when that fails, puts back what it made before it throws.
class OpenedStudy {
 public:
  explicit OpenedStudy(const std::filesystem::path& study, bool keep_answers = false);
  ~OpenedStudy();
  OpenedStudy(const OpenedStudy&) = delete;
  OpenedStudy& operator=(const OpenedStudy&) = delete;
  StudyStore& store() { return *store_; }

 private:
  void PutBack();
  std::filesystem::path study_, db_, first_new_;
  bool empty_db_, new_db_, keep_answers_;
  int exceptions_;  // std::uncaught_exceptions() when opened
  std::optional<StudyStore> store_;
};

}  // namespace facestudy::store
