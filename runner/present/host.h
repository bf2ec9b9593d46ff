#pragma once
// The machine a session runs on: its name for the session record, and real-time
// priority for the presenter (SCHED_FIFO, as Psychtoolbox's Priority()).

#include <string>

namespace facestudy::present {

// "host (Linux 6.1.0 x86_64, 16 cores)".
std::string MachineName();

// Raises this thread (and the threads it starts afterwards, such as the driver's) to
// SCHED_FIFO priority 10 while it lives, and drops back to normal scheduling when it
// ends, however the session ends. Needs root, CAP_SYS_NICE or an rtprio limit; without,
// the session runs at normal priority and warning() says why.
class RealtimePriority {
 public:
  explicit RealtimePriority(bool wanted);
  ~RealtimePriority();
  RealtimePriority(const RealtimePriority&) = delete;
  RealtimePriority& operator=(const RealtimePriority&) = delete;

  // "normal" or "SCHED_FIFO 10", for the session record.
  const std::string& scheduling() const { return scheduling_; }
  const std::string& warning() const { return warning_; }  // empty when none

 private:
  bool raised_ = false;
  std::string scheduling_ = "normal", warning_;
};

}  // namespace facestudy::present
