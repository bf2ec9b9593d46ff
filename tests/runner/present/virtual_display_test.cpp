// The display adapter: $DISPLAY used as it is; without it, an Xvfb of its own, stopped
// again (where this machine has Xvfb).
#include "runner/present/virtual_display.h"

#include <gtest/gtest.h>
#include <stdlib.h>

#include <filesystem>
#include <optional>
#include <string>

namespace facestudy::present {
namespace {

// Sets or unsets DISPLAY for one test and puts it back after.
class DisplayVariable {
 public:
  explicit DisplayVariable(const char* value) {
    if (const char* old = std::getenv("DISPLAY")) old_ = old;
    if (value)
      ::setenv("DISPLAY", value, 1);
    else
      ::unsetenv("DISPLAY");
  }
  ~DisplayVariable() {
    if (old_)
      ::setenv("DISPLAY", old_->c_str(), 1);
    else
      ::unsetenv("DISPLAY");
  }

 private:
  std::optional<std::string> old_;
};

TEST(VirtualDisplay, UsesDisplayWhenSet) {
  const DisplayVariable set(":42");
  {
    const VirtualDisplay d;
    EXPECT_TRUE(d.available());
    EXPECT_EQ(d.note(), "");
    EXPECT_STREQ(std::getenv("DISPLAY"), ":42");
  }
  EXPECT_STREQ(std::getenv("DISPLAY"), ":42");  // not its own: left as it was
}

TEST(VirtualDisplay, StartsAndStopsAnXvfbWithoutDisplay) {
  if (!std::filesystem::exists("/usr/bin/Xvfb")) GTEST_SKIP() << "no /usr/bin/Xvfb";
  const DisplayVariable unset(nullptr);
  std::string display;
  {
    const VirtualDisplay d;
    ASSERT_TRUE(d.available()) << d.note();
    ASSERT_NE(std::getenv("DISPLAY"), nullptr);
    display = std::getenv("DISPLAY");
    EXPECT_EQ(d.note(), "on Xvfb " + display + " (no vsync: paced timing)");
    const int n = std::stoi(display.substr(1));
    EXPECT_GE(n, 70);
    EXPECT_LT(n, 90);
    EXPECT_TRUE(std::filesystem::exists("/tmp/.X" + std::to_string(n) + "-lock"));
  }
  EXPECT_EQ(std::getenv("DISPLAY"), nullptr);
}

}  // namespace
}  // namespace facestudy::present
