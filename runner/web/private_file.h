#pragma once
// Files only their owner may read (the study's Prolific ids, the dashboard's token).

#include <filesystem>
#include <string>

namespace facestudy::web {

// Writes `bytes` to `path`: to a temporary sibling made with mode 0600 before a byte is
// written, synced, then renamed into place (never half-written, never readable by others).
// Throws InputError(path) when it cannot.
void WritePrivateFile(const std::filesystem::path& path, const std::string& bytes);

}  // namespace facestudy::web
