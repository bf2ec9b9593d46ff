// The references for the presenter's dropped frames: what this machine drops with nothing
// of facestudy's work, paced at the same deadlines (every 1/HZ s by the steady clock:
// present::NextPacedDeadline) for SECONDS, counted by the presenter's rule
// (present::DroppedByInterval).
//   --wake: a thread that only wakes at the deadlines (the scheduler's floor);
//   --swap: a full-screen GLFW window (OpenGL 3.3 core, as the presenter's: no depth or
//           stencil) on $DISPLAY that clears (finished before the deadline) and swaps at
//           each deadline, then glFinish: the least a presenter that draws can do.
// What these drop, no presenter on the machine could have shown in time.
//   pacing_bench --wake|--swap SECONDS [HZ] [--realtime]
// --realtime: SCHED_FIFO 10, as facestudy run --realtime (needs root or CAP_SYS_NICE).
#define GL_GLEXT_PROTOTYPES
#include <GL/glcorearb.h>
#include <GLFW/glfw3.h>
#include <sched.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "bench/bench_util.h"
#include "runner/present/swap_clock.h"

namespace {
using facestudy::bench::Clock;
double Ms(Clock::duration d) {
  return std::chrono::duration<double, std::milli>(d).count();
}
// A full-screen OpenGL 3.3 core window with swap interval 1, or null (said why).
GLFWwindow* OpenWindow() {
  if (!glfwInit()) {
    std::fprintf(stderr, "pacing_bench: no display\n");
    return nullptr;
  }
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_DEPTH_BITS, 0);
  glfwWindowHint(GLFW_STENCIL_BITS, 0);
  GLFWmonitor* monitor = glfwGetPrimaryMonitor();
  const GLFWvidmode* mode = glfwGetVideoMode(monitor);
  GLFWwindow* window =
      glfwCreateWindow(mode->width, mode->height, "pacing_bench", monitor, nullptr);
  if (!window) {
    std::fprintf(stderr, "pacing_bench: no OpenGL 3.3 core window\n");
    return nullptr;
  }
  glfwMakeContextCurrent(window);
  glfwSwapInterval(1);
  return window;
}

// What pacing `refreshes` swaps by the clock looks like on this machine.
struct Paced {
  int refreshes = 0, dropped = 0;
  double longest_ms = 0;
  std::vector<double> late_ms, work_ms;  // after the deadline; clear + swap + glFinish
};

// Paces swaps (or, without a window, wake-ups alone) at `hz` for `seconds`.
Paced Pace(GLFWwindow* window, double hz, double seconds) {
  const bool swap = window != nullptr;
  const auto period =
      std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(1 / hz));
  const int refreshes = static_cast<int>(seconds * hz);
  std::vector<double> late_ms, work_ms;
  late_ms.reserve(static_cast<size_t>(refreshes));
  int dropped = 0;
  double longest_ms = 0;
  auto next = Clock::now(), last = next;
  for (int i = 0; i < refreshes; ++i) {
    next = facestudy::present::NextPacedDeadline(next, period, Clock::now());
    const auto draw_start = Clock::now();
    if (swap) {
      glClearColor(0.42f, 0.42f, (i % 2) ? 0.45f : 0.44f, 1);
      glClear(GL_COLOR_BUFFER_BIT);
      glFinish();  // drawn before the deadline, as the presenter does
    }
    const double draw_ms = Ms(Clock::now() - draw_start);
    std::this_thread::sleep_until(next);
    const auto swap_start = Clock::now();
    if (swap) {
      glfwSwapBuffers(window);
      glFinish();
      glfwPollEvents();
    }
    const auto now = Clock::now();
    late_ms.push_back(Ms(swap_start - next));
    work_ms.push_back(draw_ms + Ms(now - swap_start));
    const double dt = std::chrono::duration<double>(now - last).count();
    if (i > 0) {
      longest_ms = std::max(longest_ms, 1e3 * dt);
      dropped += facestudy::present::DroppedByInterval(dt, 1 / hz);
    }
    last = now;
  }
  return {refreshes, dropped, longest_ms, std::move(late_ms), std::move(work_ms)};
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3 || (std::strcmp(argv[1], "--wake") != 0 && std::strcmp(argv[1], "--swap") != 0)) {
    std::fprintf(stderr, "usage: pacing_bench --wake|--swap SECONDS [HZ] [--realtime]\n");
    return 2;
  }
  const bool swap = std::strcmp(argv[1], "--swap") == 0;
  const double seconds = std::atof(argv[2]);
  double hz = 90;
  bool realtime = false;
  for (int i = 3; i < argc; ++i) {
    if (std::strcmp(argv[i], "--realtime") == 0)
      realtime = true;
    else
      hz = std::atof(argv[i]);
  }
  if (!(seconds > 0) || !(hz > 0)) {
    std::fprintf(stderr, "pacing_bench: SECONDS and HZ must be positive\n");
    return 2;
  }
  std::string sched = "normal";
  if (realtime) {
    sched_param rt{};
    rt.sched_priority = 10;
    if (sched_setscheduler(0, SCHED_FIFO, &rt) == 0)
      sched = "SCHED_FIFO 10";
    else
      std::fprintf(stderr, "pacing_bench: no real-time priority (%s)\n", std::strerror(errno));
  }
  GLFWwindow* window = swap ? OpenWindow() : nullptr;
  if (swap && !window) return 2;
  Paced r = Pace(window, hz, seconds);
  const int refreshes = r.refreshes, dropped = r.dropped;
  const double longest_ms = r.longest_ms;
  std::vector<double>& late_ms = r.late_ms;
  const std::vector<double>& work_ms = r.work_ms;
  if (window) glfwTerminate();
  std::sort(late_ms.begin(), late_ms.end());
  std::printf(
      "reference, %s (%s, %d refreshes at %.0f Hz, %.0f s): dropped %d, longest interval "
      "%.2f ms, wake-up late by median %.3f ms, worst %.2f ms",
      swap ? "clearing and swapping alone" : "waking alone", sched.c_str(), refreshes, hz, seconds,
      dropped, longest_ms, late_ms[late_ms.size() / 2], late_ms.back());
  if (swap) std::printf(", work per refresh median %.2f ms", facestudy::bench::Median(work_ms));
  std::printf("\n");
  return 0;
}
