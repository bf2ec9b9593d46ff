#include "runner/web/stop_signals.h"

#include <pthread.h>

#include <atomic>
#include <ctime>
#include <thread>

namespace facestudy::web {

StopSignals::StopSignals() {
  sigemptyset(&stop_signals_);
  sigaddset(&stop_signals_, SIGINT);
  sigaddset(&stop_signals_, SIGTERM);
  pthread_sigmask(SIG_BLOCK, &stop_signals_, &old_mask_);
}

StopSignals::~StopSignals() {
  const timespec now = {0, 0};
  while (sigtimedwait(&stop_signals_, nullptr, &now) > 0) {
  }
  pthread_sigmask(SIG_SETMASK, &old_mask_, nullptr);
}

int StopSignals::Run(const std::function<void()>& run, const std::function<void()>& stop) {
  std::atomic<bool> finished = false;
  std::atomic<int> stopped_by = 0;
  std::thread watcher([this, &finished, &stopped_by, &stop] {
    int sig = 0;
    sigwait(&stop_signals_, &sig);
    if (finished) return;  // woken by Run below: `run` has returned
    stopped_by = sig;
    stop();
  });
  auto end_watcher = [&] {
    finished = true;
    pthread_kill(watcher.native_handle(), SIGTERM);  // no-op when it has woken already
    watcher.join();
  };
  try {
    run();
  } catch (...) {
    end_watcher();
    throw;
  }
  end_watcher();
  return stopped_by;
}

}  // namespace facestudy::web
