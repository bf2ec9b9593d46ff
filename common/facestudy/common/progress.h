#pragma once
// Progress of long work: a bar redrawn in place when stderr is a terminal, plain log
// lines ("actors: 12/37 recordings") otherwise, so logs of CI runs stay readable. Library
// code writes nothing itself: the text goes to the process's progress sink, which the
// command line sets to stderr (SetProgressSink); without one, progress is not shown.

#include <chrono>
#include <functional>
#include <string>

namespace facestudy {

// Where progress text goes (written as given: "\r" redraws the bar on a terminal).
// Set once at start-up, before any work; empty: progress is dropped.
using ProgressSink = std::function<void(const std::string& text)>;
void SetProgressSink(ProgressSink sink);

class Progress {
 public:
  // stage: short name shown before the bar; total: number of steps (> 0).
  // quiet: print nothing at all (tests, --quiet).
  Progress(std::string stage, int total, bool quiet = false);
  ~Progress();
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;

  // Marks one more step done; `what` names the step just finished.
  void Step(const std::string& what = {});
  // Ends the bar (also done by the destructor).
  void Finish();

 private:
  std::string stage_;
  int total_, done_ = 0;
  bool quiet_, tty_, finished_ = false;
  std::chrono::steady_clock::time_point start_, last_log_;
};

}  // namespace facestudy
