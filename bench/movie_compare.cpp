// Compares two folders of movies frame by frame (decoded to RGB24): for every movie that
// both hold, the frame count, the PSNR of each frame pair (dB over the RGB channels,
// peak 255; inf for equal frames) as minimum and mean, and the largest difference of one
// channel of one pixel. Prints one row per movie and a last row for all; exits 1 when a
// movie is missing from the second folder or differs in size or frame count.
//
// usage: movie_compare DIR_A DIR_B
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <string>
#include <vector>

#include "media/movie_reader.h"

namespace fs = std::filesystem;

namespace {

struct Compared {
  int frames = 0;
  double min_psnr = std::numeric_limits<double>::infinity(), sum_mse = 0;
  int max_diff = 0;
  bool same_shape = true;
};

Compared CompareMovies(const fs::path& a, const fs::path& b) {
  facestudy::video::MovieReader ra(a), rb(b);
  Compared c;
  if (ra.width() != rb.width() || ra.height() != rb.height()) return c.same_shape = false, c;
  std::vector<uint8_t> fa, fb;
  for (;;) {
    const bool ha = ra.Next(&fa), hb = rb.Next(&fb);
    if (ha != hb) return c.same_shape = false, c;
    if (!ha) break;
    double se = 0;
    for (size_t i = 0; i < fa.size(); ++i) {
      const int d = std::abs(int(fa[i]) - int(fb[i]));
      c.max_diff = std::max(c.max_diff, d);
      se += double(d) * d;
    }
    const double mse = se / double(fa.size());
    c.sum_mse += mse;
    c.min_psnr = std::min(c.min_psnr, mse > 0 ? 10 * std::log10(255.0 * 255.0 / mse)
                                              : std::numeric_limits<double>::infinity());
    ++c.frames;
  }
  return c;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: movie_compare DIR_A DIR_B\n");
    return 2;
  }
  std::vector<fs::path> movies;
  for (const auto& e : fs::directory_iterator(argv[1]))
    if (e.path().extension() == ".mp4") movies.push_back(e.path().filename());
  std::sort(movies.begin(), movies.end());
  int status = 0, frames = 0, worst_diff = 0;
  double worst_psnr = std::numeric_limits<double>::infinity(), sum_mse = 0;
  std::printf("%-28s %7s %12s %12s %9s\n", "movie", "frames", "min PSNR dB", "mean PSNR dB",
              "max diff");
  for (const fs::path& m : movies) {
    const fs::path other = fs::path(argv[2]) / m;
    if (!fs::exists(other)) {
      std::printf("%-28s missing from %s\n", m.c_str(), argv[2]);
      status = 1;
      continue;
    }
    const Compared c = CompareMovies(fs::path(argv[1]) / m, other);
    if (!c.same_shape) {
      std::printf("%-28s differs in size or frame count\n", m.c_str());
      status = 1;
      continue;
    }
    const double mean_mse = c.sum_mse / std::max(1, c.frames);
    const double mean_psnr = mean_mse > 0 ? 10 * std::log10(255.0 * 255.0 / mean_mse)
                                          : std::numeric_limits<double>::infinity();
    std::printf("%-28s %7d %12.2f %12.2f %9d\n", m.c_str(), c.frames, c.min_psnr, mean_psnr,
                c.max_diff);
    frames += c.frames, sum_mse += c.sum_mse;
    worst_psnr = std::min(worst_psnr, c.min_psnr), worst_diff = std::max(worst_diff, c.max_diff);
  }
  const double all_mse = sum_mse / std::max(1, frames);
  std::printf("%-28s %7d %12.2f %12.2f %9d\n", "all", frames, worst_psnr,
              all_mse > 0 ? 10 * std::log10(255.0 * 255.0 / all_mse)
                          : std::numeric_limits<double>::infinity(),
              worst_diff);
  return status;
}
