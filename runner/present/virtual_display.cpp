#include "runner/present/virtual_display.h"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <thread>

namespace facestudy::present {

namespace fs = std::filesystem;

namespace {
constexpr const char* kXvfb = "/usr/bin/Xvfb";
constexpr int kFirstDisplay = 70, kEndDisplay = 90;  // :70 to :89
constexpr std::chrono::milliseconds kStartUp{1500};
}  // namespace

VirtualDisplay::VirtualDisplay() {
  if (std::getenv("DISPLAY")) {
    available_ = true;
    return;
  }
  if (!fs::exists(kXvfb)) {
    note_ = "skipped: no display and no Xvfb (apt-get install xvfb)";
    return;
  }
  int n = kFirstDisplay;
  while (n < kEndDisplay && fs::exists("/tmp/.X" + std::to_string(n) + "-lock")) ++n;
  std::string display = ":" + std::to_string(n);
  char arg0[] = "Xvfb", arg2[] = "-screen", arg3[] = "0", arg4[] = "1280x1024x24";
  char* argv[] = {arg0, display.data(), arg2, arg3, arg4, nullptr};
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, 1, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&fa, 2, "/dev/null", O_WRONLY, 0);
  if (posix_spawn(&xvfb_, kXvfb, &fa, nullptr, argv, environ) != 0) xvfb_ = 0;
  posix_spawn_file_actions_destroy(&fa);
  if (!xvfb_) {
    note_ = "skipped: Xvfb could not be started";
    return;
  }
  ::setenv("DISPLAY", display.c_str(), 1);
  std::this_thread::sleep_for(kStartUp);
  available_ = true;
  note_ = "on Xvfb " + display + " (no vsync: paced timing)";
}

VirtualDisplay::~VirtualDisplay() {
  if (!xvfb_) return;
  ::kill(xvfb_, SIGTERM);
  ::waitpid(xvfb_, nullptr, 0);
  ::unsetenv("DISPLAY");
}

}  // namespace facestudy::present
