#include "facestudy/common/progress.h"

#include <unistd.h>

#include <cstdio>

namespace facestudy {

namespace {

ProgressSink& Sink() {
  static ProgressSink sink;
  return sink;
}

void Emit(const std::string& text) {
  if (Sink()) Sink()(text);
}

}  // namespace

void SetProgressSink(ProgressSink sink) {
  Sink() = std::move(sink);
}

Progress::Progress(std::string stage, int total, bool quiet)
    : stage_(std::move(stage)),
      total_(total > 0 ? total : 1),
      quiet_(quiet),
      tty_(::isatty(STDERR_FILENO) == 1),
      start_(std::chrono::steady_clock::now()),
      last_log_(start_) {}

Progress::~Progress() {
  Finish();
}

void Progress::Step(const std::string& what) {
  ++done_;
  if (quiet_) return;
  const auto now = std::chrono::steady_clock::now();
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  if (tty_) {
    constexpr int kWidth = 30;
    const int filled = done_ * kWidth / total_;
    std::string bar(filled, '#');
    bar.resize(kWidth, '.');
    char line[256];
    std::snprintf(line, sizeof line, "\r%s [%s] %d/%d %5.1fs %-28.28s", stage_.c_str(), bar.c_str(),
                  done_, total_, elapsed, what.c_str());
    Emit(line);
  } else if (done_ == total_ || now - last_log_ > std::chrono::seconds(2) || done_ == 1) {
    char line[512];
    std::snprintf(line, sizeof line, "%s: %d/%d %s (%.1f s)\n", stage_.c_str(), done_, total_,
                  what.c_str(), elapsed);
    Emit(line);
    last_log_ = now;
  }
}

void Progress::Finish() {
  if (finished_) return;
  finished_ = true;
  if (!quiet_ && tty_ && done_ > 0) Emit("\n");
}

}  // namespace facestudy
