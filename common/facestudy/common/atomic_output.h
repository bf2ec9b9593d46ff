#pragma once
// Atomic output: nothing half-written is ever left under the final name.
// A file is written to a temporary sibling and renamed into place on Commit(); a
// folder is assembled in a temporary sibling folder and renamed on Commit(). If the
// object is destroyed without Commit() (an exception, a bad input found late) the
// temporary is removed.

#include <filesystem>
#include <fstream>
#include <string>

namespace facestudy {

// A file written under a temporary name, renamed to `path` by Commit().
class AtomicFile {
 public:
  // Opens `path`.tmp-<pid> for binary writing. Throws InputError naming `path` when the
  // folder cannot be written.
  explicit AtomicFile(std::filesystem::path path);
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  std::ofstream& stream() { return out_; }
  // Flushes, closes and renames into place. Throws InputError if the write failed.
  void Commit();

 private:
  std::filesystem::path path_, tmp_;
  std::ofstream out_;
  bool committed_ = false;
};

// Writes `bytes` to `path` atomically (AtomicFile in one call).
void WriteFileAtomically(const std::filesystem::path& path, const std::string& bytes);

// A folder built under a temporary sibling name, which replaces `path` on Commit().
// An existing `path` is replaced only when it is an earlier output of the same kind:
// empty, or holding the file `signature` (manifest.json for a stimulus set), so that a
// mistyped --out never deletes a folder of the user's. Otherwise the constructor throws
// InputError(path) before anything is written.
class AtomicFolder {
 public:
  explicit AtomicFolder(std::filesystem::path path, const std::string& signature = {});
  ~AtomicFolder();
  AtomicFolder(const AtomicFolder&) = delete;
  AtomicFolder& operator=(const AtomicFolder&) = delete;

  // The temporary folder to write into.
  const std::filesystem::path& staging() const { return tmp_; }
  // Replaces `path` (removing an earlier version of it) with the staging folder.
  void Commit();

 private:
  std::filesystem::path path_, tmp_;
  bool committed_ = false;
};

}  // namespace facestudy
