#pragma once
// Rewriting an MP4 (or QuickTime) movie with its index (the moov box) before the media
// (faststart), without re-encoding: every stream's packets copied as they are
// (libavformat). What a browser needs to play a movie as it arrives; `facestudy import`
// does it to every movie it copies that lacks it.

#include <filesystem>

namespace facestudy::video {

// Writes `destination` (through a temporary name, renamed when whole) as `source` with its
// streams copied and the index first. Throws InputError(source, 0, ...) for a file that
// cannot be opened or read as a movie, InputError(destination, 0, ...) for one that cannot
// be written; nothing is left at `destination` then.
void RemuxFaststart(const std::filesystem::path& source, const std::filesystem::path& destination);

}  // namespace facestudy::video
