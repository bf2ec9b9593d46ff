#pragma once
// A display for the window where there may be none (the demo's visual session, a
// headless machine): the X display in $DISPLAY when it is set, else an Xvfb server
// (/usr/bin/Xvfb, one 1280x1024x24 screen) started on the first display number from :70
// to :89 without an X lock file (/tmp/.X<n>-lock), with $DISPLAY set to it. RAII: the
// Xvfb it started is stopped (SIGTERM, waited for) and $DISPLAY unset by the destructor.
// Not a display of its own: GLFW (glfw_display.h) opens the window on it. Xvfb has no
// vsync, so sessions on it are paced. Non-copyable; one at a time per process (it sets
// the process's environment).

#include <sys/types.h>

#include <string>

namespace facestudy::present {

class VirtualDisplay {
 public:
  // Uses $DISPLAY, or starts Xvfb and waits 1.5 s for it to take connections.
  VirtualDisplay();
  ~VirtualDisplay();
  VirtualDisplay(const VirtualDisplay&) = delete;
  VirtualDisplay& operator=(const VirtualDisplay&) = delete;

  // A display is there to open a window on ($DISPLAY was set, or Xvfb started).
  bool available() const { return available_; }
  // What it did, for people: "" when $DISPLAY was set; "on Xvfb :70 (no vsync: paced
  // timing)"; "skipped: no display and no Xvfb (apt-get install xvfb)"; "skipped: Xvfb
  // could not be started".
  const std::string& note() const { return note_; }

 private:
  pid_t xvfb_ = 0;  // the Xvfb started here; 0 for none
  bool available_ = false;
  std::string note_;
};

}  // namespace facestudy::present
