#include "runner/present/swap_clock.h"

#include <GL/glx.h>
#include <GL/glxext.h>

// GLFW's native access (glfw3native.h), declared here: that header also pulls in the
// XRandR headers, which the presenter does not otherwise need.
extern "C" {
struct GLFWwindow;
Display* glfwGetX11Display(void);
GLXWindow glfwGetGLXWindow(GLFWwindow* window);
}

#include <cstdlib>
#include <cstring>

namespace facestudy::present {

namespace {

class OmlSwapClock final : public SwapClock {
 public:
  OmlSwapClock(Display* display, GLXDrawable drawable, PFNGLXWAITFORSBCOMLPROC wait)
      : display_(display), drawable_(drawable), wait_(wait) {}
  bool WaitForSwaps(std::chrono::steady_clock::time_point* when, int64_t* msc) override {
    int64_t ust = 0, sbc = 0;
    if (!wait_(display_, drawable_, 0, &ust, msc, &sbc) || ust <= 0) return false;
    // UST counts microseconds of CLOCK_MONOTONIC, the steady clock's own clock on Linux.
    const auto t = std::chrono::steady_clock::time_point(std::chrono::microseconds(ust));
    // A driver whose UST runs on another clock is not trusted.
    if (std::chrono::abs(std::chrono::steady_clock::now() - t) > std::chrono::seconds(1))
      return false;
    *when = t;
    return true;
  }

 private:
  Display* display_;
  GLXDrawable drawable_;
  PFNGLXWAITFORSBCOMLPROC wait_;
};

}  // namespace

std::unique_ptr<SwapClock> SwapClock::ForWindow(GLFWwindow* window) {
  if (std::getenv("FACESTUDY_NO_OML")) return nullptr;
  Display* display = glfwGetX11Display();
  if (!display) return nullptr;
  const GLXWindow drawable = glfwGetGLXWindow(window);
  if (!drawable) return nullptr;
  const char* ext = glXQueryExtensionsString(display, DefaultScreen(display));
  if (!ext || !std::strstr(ext, "GLX_OML_sync_control")) return nullptr;
  auto wait = reinterpret_cast<PFNGLXWAITFORSBCOMLPROC>(
      glXGetProcAddressARB(reinterpret_cast<const GLubyte*>("glXWaitForSbcOML")));
  if (!wait) return nullptr;
  return std::make_unique<OmlSwapClock>(display, drawable, wait);
}

}  // namespace facestudy::present
