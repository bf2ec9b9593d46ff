#include "runner/web/browser_timing.h"

#include "facestudy/common/input_error.h"

namespace facestudy::web {

void CheckBrowserTiming(const protocol::Protocol& p) {
  if (p.timing_policy == "vsync" && !p.online.allow_browser_timing)
    throw InputError(p.file.string(), 0,
                     "asks for vsync timing ([timing] policy = \"vsync\"), which a browser cannot "
                     "promise: set [online] allow_browser_timing = true to run it online, with "
                     "its sessions marked browser");
}

}  // namespace facestudy::web
