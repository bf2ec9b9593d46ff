// The stimulus set's encode stage by itself: reads raw RGB24 frames (what ffmpeg's
// `-f rawvideo -pix_fmt rgb24` writes) into memory and encodes them with the project's
// H264Mp4Writer at the stimulus set's settings (480 x 640 by default, 30 fps, libx264
// preset veryfast, CRF 16, one thread). Prints the frames and the seconds spent in Add and
// Finish, reading excluded, so bench/stimuli_bench.sh can set them beside ffmpeg's own
// libx264 on the same frames.
//   encode_bench RAW_RGB24 OUT.mp4 [WIDTH HEIGHT]
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <vector>

#include "bench/bench_util.h"
#include "media/h264_writer.h"

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: %s RAW_RGB24 OUT.mp4 [WIDTH HEIGHT]\n", argv[0]);
    return 2;
  }
  facestudy::video::H264Options o;
  if (argc > 4) o.width = std::atoi(argv[3]), o.height = std::atoi(argv[4]);
  std::ifstream in(argv[1], std::ios::binary);
  if (!in) {
    std::fprintf(stderr, "encode_bench: %s: cannot be read\n", argv[1]);
    return 2;
  }
  const std::vector<uint8_t> raw((std::istreambuf_iterator<char>(in)),
                                 std::istreambuf_iterator<char>());
  const size_t frame_bytes = static_cast<size_t>(o.width) * o.height * 3;
  if (raw.empty() || raw.size() % frame_bytes != 0) {
    std::fprintf(stderr, "encode_bench: %s: not whole %d x %d RGB24 frames\n", argv[1], o.width,
                 o.height);
    return 2;
  }
  try {
    std::vector<std::vector<uint8_t>> frames;
    for (size_t off = 0; off < raw.size(); off += frame_bytes)
      frames.emplace_back(raw.begin() + static_cast<long>(off),
                          raw.begin() + static_cast<long>(off + frame_bytes));
    const auto t0 = facestudy::bench::Clock::now();
    facestudy::video::H264Mp4Writer w(argv[2], o);
    for (const auto& f : frames) w.Add(f);
    w.Finish();
    const double s = std::chrono::duration<double>(facestudy::bench::Clock::now() - t0).count();
    std::printf("%zu frames %.3f s\n", raw.size() / frame_bytes, s);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "encode_bench: %s\n", e.what());
    return 2;
  }
  return 0;
}
