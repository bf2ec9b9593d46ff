// A vsync protocol online only when it allows browser timing.
#include "runner/web/browser_timing.h"

#include <gtest/gtest.h>

#include "facestudy/common/input_error.h"

namespace facestudy::web {
namespace {

protocol::Protocol WithTiming(const std::string& policy, bool allow_browser_timing) {
  protocol::Protocol p;
  p.file = "studies/lab.toml";
  p.timing_policy = policy;
  p.online.allow_browser_timing = allow_browser_timing;
  return p;
}

TEST(BrowserTiming, AVsyncProtocolIsRefusedUnlessItAllowsBrowserTiming) {
  try {
    CheckBrowserTiming(WithTiming("vsync", false));
    FAIL() << "a vsync protocol ran online";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "studies/lab.toml");
    EXPECT_NE(std::string(e.what()).find("set [online] allow_browser_timing = true"),
              std::string::npos)
        << e.what();
  }
  EXPECT_NO_THROW(CheckBrowserTiming(WithTiming("vsync", true)));
}

TEST(BrowserTiming, APacedProtocolRunsOnlineEitherWay) {
  EXPECT_NO_THROW(CheckBrowserTiming(WithTiming("paced-ok", false)));
  EXPECT_NO_THROW(CheckBrowserTiming(WithTiming("paced-ok", true)));
}

}  // namespace
}  // namespace facestudy::web
