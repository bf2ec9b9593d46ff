#include "facestudy/common/atomic_output.h"

#include <fcntl.h>
#include <sys/statvfs.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <system_error>

#include "facestudy/common/input_error.h"

namespace facestudy {
namespace fs = std::filesystem;

namespace {
fs::path TempSibling(const fs::path& path) {
  fs::path tmp = path;
  tmp += ".tmp-" + std::to_string(::getpid());
  return tmp;
}

// fsync of a written file; a failure is the disk's (EIO, ENOSPC on some file systems).
void SyncToDisk(const fs::path& file) {
  const int fd = ::open(file.c_str(), O_RDONLY | O_CLOEXEC);
  const bool ok = fd >= 0 && ::fsync(fd) == 0;
  const int err = errno;
  if (fd >= 0) ::close(fd);
  if (!ok)
    throw InputError(file.string(), 0, std::string("cannot be synced to disk: ") + strerror(err));
}

}  // namespace

AtomicFile::AtomicFile(fs::path path) : path_(std::move(path)), tmp_(TempSibling(path_)) {
  if (path_.has_parent_path()) {
    std::error_code ec;
    fs::create_directories(path_.parent_path(), ec);
  }
  out_.open(tmp_, std::ios::binary | std::ios::trunc);
  if (!out_) throw InputError(path_.string(), 0, "cannot be written (folder missing or read-only)");
}

AtomicFile::~AtomicFile() {
  if (!committed_) {
    out_.close();
    std::error_code ec;
    fs::remove(tmp_, ec);
  }
}

void AtomicFile::Commit() {
  out_.flush();
  out_.close();
  if (!out_) {
    // A stream keeps no errno; the free space of the folder tells a full disk apart.
    struct statvfs st {};
    const fs::path dir = tmp_.has_parent_path() ? tmp_.parent_path() : fs::path(".");
    const bool full = ::statvfs(dir.c_str(), &st) == 0 &&
                      static_cast<unsigned long long>(st.f_bavail) * st.f_frsize < (1u << 16);
    throw InputError(
        path_.string(), 0,
        full ? "write failed: No space left on device" : "write failed (an I/O error, or a quota)");
  }
  SyncToDisk(tmp_);  // the bytes are on the disk before the name points at them
  std::error_code ec;
  fs::rename(tmp_, path_, ec);
  if (ec) throw InputError(path_.string(), 0, "cannot rename into place: " + ec.message());
  committed_ = true;
}

void WriteFileAtomically(const fs::path& path, const std::string& bytes) {
  AtomicFile f(path);
  f.stream().write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  f.Commit();
}

AtomicFolder::AtomicFolder(fs::path path, const std::string& signature)
    : path_(std::move(path)), tmp_(TempSibling(path_)) {
  std::error_code ec;
  if (fs::exists(path_, ec)) {
    if (!fs::is_directory(path_, ec))
      throw InputError(path_.string(), 0, "exists and is not a folder; nothing was written");
    if (!fs::is_empty(path_, ec) && !signature.empty() && !fs::exists(path_ / signature, ec))
      throw InputError(path_.string(), 0,
                       "exists and is not an earlier output of this command (it has no " +
                           signature + "); nothing was written: name a new folder or empty it");
  }
  fs::remove_all(tmp_, ec);
  fs::create_directories(tmp_, ec);
  if (ec) throw InputError(path_.string(), 0, "cannot be created: " + ec.message());
}

AtomicFolder::~AtomicFolder() {
  if (!committed_) {
    std::error_code ec;
    fs::remove_all(tmp_, ec);
  }
}

void AtomicFolder::Commit() {
  std::error_code ec;
  if (fs::exists(path_)) {
    fs::path old = path_;
    old += ".old-" + std::to_string(::getpid());
    fs::rename(path_, old, ec);
    if (ec)
      throw InputError(path_.string(), 0, "cannot replace the existing folder: " + ec.message());
    fs::rename(tmp_, path_, ec);
    fs::remove_all(old);
  } else {
    fs::rename(tmp_, path_, ec);
  }
  if (ec) throw InputError(path_.string(), 0, "cannot rename into place: " + ec.message());
  committed_ = true;
}

}  // namespace facestudy
