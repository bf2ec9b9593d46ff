#pragma once
// Serving until the operator stops it: SIGINT (Ctrl-C) and SIGTERM go to one watcher
// thread, which calls the server's stop, instead of killing the process mid-reply. A
// POSIX adapter (pthread_sigmask, sigwait); the server itself knows no signal.

#include <csignal>
#include <functional>

namespace facestudy::web {

// Blocks SIGINT and SIGTERM in the constructing thread, and so in every thread it starts
// from then on (they inherit the mask): construct it before the server's threads start.
// The destructor takes any stop signal still pending (a second Ctrl-C: ignored, as the
// first one is already stopping) and restores the thread's mask. Non-copyable.
class StopSignals {
 public:
  StopSignals();
  ~StopSignals();
  StopSignals(const StopSignals&) = delete;
  StopSignals& operator=(const StopSignals&) = delete;

  // Calls `run` (a server's blocking loop) on this thread while a watcher thread waits
  // for SIGINT or SIGTERM and then calls `stop` (which must make `run` return) once.
  // Returns the signal that stopped it, or 0 when `run` returned by itself (then `stop`
  // is not called). Exceptions of `run` propagate after the watcher has ended.
  int Run(const std::function<void()>& run, const std::function<void()>& stop);

 private:
  sigset_t stop_signals_, old_mask_;
};

}  // namespace facestudy::web
