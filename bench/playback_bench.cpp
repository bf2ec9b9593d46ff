// Decoding speed of the presenter's playback (the runner issue's figure: two 480 x 640
// H.264 clips, each at least 10x real time on one core). For each clip: a whole decode
// to BGRA with MovieReader on this thread (libavcodec with one thread), the median of
// 7 passes, as frames per second and as a multiple of the clip's 30 fps; then the two
// clips through their ClipStreams in lockstep, as the presenter pops them. Run it under
// `taskset -c 0` to hold everything to one core; bench/playback_bench.sh does, and times
// ffmpeg's own single-threaded decode of the same clips beside it.
//   playback_bench CLIP_A.mp4 CLIP_B.mp4
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <vector>

#include "bench/bench_util.h"
#include "media/h264_writer.h"
#include "media/movie_reader.h"
#include "media/probe.h"
#include "runner/playback/clip_stream.h"

using facestudy::bench::Clock;
using facestudy::bench::Median;

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: %s CLIP_A.mp4 CLIP_B.mp4\n", argv[0]);
    return 2;
  }
  try {
    std::vector<int> frames;
    for (int c = 1; c <= 2; ++c) {
      const auto info = facestudy::video::ProbeMovie(argv[c]);
      std::vector<double> seconds;
      for (int pass = 0; pass < 7; ++pass) {
        facestudy::video::MovieReader r(argv[c], facestudy::video::MovieReader::Pixels::kBgra);
        std::vector<uint8_t> f;
        int n = 0;
        const auto t0 = Clock::now();
        while (r.Next(&f)) ++n;
        seconds.push_back(std::chrono::duration<double>(Clock::now() - t0).count());
        if (n != info.frames) {
          std::fprintf(stderr, "%s: decoded %d frames, the probe found %d\n", argv[c], n,
                       info.frames);
          return 1;
        }
      }
      const double fps = info.frames / Median(seconds);
      std::printf(
          "decode %s: %dx%d, %d frames: %.0f frames/s on one thread = %.1fx real time (%.0f fps)\n",
          argv[c], info.width, info.height, info.frames, fps, fps / info.fps, info.fps);
      frames.push_back(info.frames);
    }
    const int n = std::min(frames[0], frames[1]);
    facestudy::playback::ClipStream a(argv[1], n), b(argv[2], n);
    const int pops = 4 * n;
    const auto t0 = Clock::now();
    for (int i = 0; i < pops; ++i) a.Pop(), b.Pop();
    const double s = std::chrono::duration<double>(Clock::now() - t0).count();
    std::printf(
        "lockstep pair through ring buffers: %d frame pairs (4 loops) in %.3f s = %.0f pairs/s"
        " = %.1fx real time at 30 fps (underruns while popping flat out: %d + %d)\n",
        pops, s, pops / s, pops / s / 30, a.underruns(), b.underruns());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "playback_bench: %s\n", e.what());
    return 2;
  }
  return 0;
}
