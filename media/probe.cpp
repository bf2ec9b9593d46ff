#include "media/probe.h"

#include <fstream>

#include "media/movie_reader.h"

namespace facestudy::video {

MovieInfo ProbeMovie(const std::filesystem::path& path, std::vector<std::vector<uint8_t>>* frames) {
  MovieInfo info;
  MovieReader reader(path);
  info.width = reader.width(), info.height = reader.height();
  info.codec = reader.codec();
  info.pixel_format = reader.pixel_format();
  info.fps = reader.fps();
  std::vector<uint8_t> rgb;
  while (reader.Next(frames ? &rgb : nullptr)) {
    ++info.frames;
    if (frames) frames->push_back(std::move(rgb));
  }
  // faststart: the moov box comes before mdat in the file.
  std::ifstream in(path, std::ios::binary);
  std::string head(64 * 1024, '\0');
  in.read(head.data(), static_cast<std::streamsize>(head.size()));
  const size_t moov = head.find("moov"), mdat = head.find("mdat");
  info.faststart = moov != std::string::npos && (mdat == std::string::npos || moov < mdat);
  return info;
}

}  // namespace facestudy::video
