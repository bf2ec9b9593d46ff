#pragma once
// RequireRegularFile: the check every reader of a user's file makes before it opens it.
// Opening a named pipe blocks until something writes into it (for ever, when nothing
// does), and a device never ends; a folder opens and then fails to read. Each is refused
// by name, before the open.

#include <filesystem>
#include <string>

#include "facestudy/common/input_error.h"

namespace facestudy {

// Throws InputError(path, 0, "is a named pipe, not a regular file") (a folder, a
// device, a socket likewise) when `path` exists and is not a regular file, symbolic
// links followed. A path that does not exist is left to the reader's own message.
inline void RequireRegularFile(const std::filesystem::path& path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::file_status s = fs::status(path, ec);
  if (ec || !fs::exists(s) || fs::is_regular_file(s)) return;
  const char* what = fs::is_directory(s)                                ? "a folder"
                     : fs::is_fifo(s)                                   ? "a named pipe"
                     : fs::is_socket(s)                                 ? "a socket"
                     : fs::is_block_file(s) || fs::is_character_file(s) ? "a device"
                                                                        : "not a file";
  throw InputError(path.string(), 0, std::string("is ") + what + ", not a regular file");
}

}  // namespace facestudy
