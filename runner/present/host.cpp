#include "runner/present/host.h"

#include <sched.h>
#include <sys/utsname.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <thread>

namespace facestudy::present {

namespace {
constexpr int kRealtimePriority = 10;  // SCHED_FIFO, with --realtime
}

std::string MachineName() {
  char host[256] = {0};
  gethostname(host, sizeof host - 1);
  utsname u{};
  uname(&u);
  return std::string(host) + " (" + u.sysname + " " + u.release + " " + u.machine + ", " +
         std::to_string(std::thread::hardware_concurrency()) + " cores)";
}

RealtimePriority::RealtimePriority(bool wanted) {
  if (!wanted) return;
  sched_param rt{};
  rt.sched_priority = kRealtimePriority;
  if (sched_setscheduler(0, SCHED_FIFO, &rt) == 0) {
    raised_ = true;
    scheduling_ = "SCHED_FIFO " + std::to_string(kRealtimePriority);
  } else {
    warning_ = std::string("no real-time priority (") + std::strerror(errno) +
               "; needs root, CAP_SYS_NICE or an rtprio limit): running at normal priority";
  }
}

RealtimePriority::~RealtimePriority() {
  if (!raised_) return;
  sched_param normal{};
  normal.sched_priority = 0;
  sched_setscheduler(0, SCHED_OTHER, &normal);
}

}  // namespace facestudy::present
