# media: H.264/MP4 writing, reading and probing (FFmpeg), used by stimuli and runner alike;
# one target, so that playback links video alone. Includes nothing of the other modules.
find_package(Threads REQUIRED)
add_library(facestudy_media
  h264_writer.cpp
  movie_reader.cpp
  probe.cpp
  file_digest.cpp
  transcode.cpp
  remux.cpp
  audio_track.cpp
  background_encoder.cpp)
facestudy_include_root(facestudy_media media)
target_link_libraries(facestudy_media
  PUBLIC facestudy_common Threads::Threads
  PRIVATE facestudy_warnings PkgConfig::FFMPEG)
