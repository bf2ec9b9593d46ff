#pragma once
// The fixture of the WebStudy tests: a protocol of two items (Happy, Sad) x A/B in two
// blocks (4 trials), with a questionnaire, in a temporary folder; no movie is read.

#include <gtest/gtest.h>

#include <filesystem>
#include <functional>
#include <map>
#include <nlohmann/json.hpp>
#include <string>

#include "runner/protocol/protocol.h"
#include "runner/web/web_study.h"
#include "tests/temp_dir.h"

namespace facestudy::web {

namespace fs = std::filesystem;
using nlohmann::json;

class WebStudyTest : public test::TempDir {
 public:
  void SetUp() override {
    TempDir::SetUp();
    fs::create_directories(dir_ / "stimuli");
    p_.file = dir_ / "p.toml";
    p_.name = "webtest";
    p_.stimuli = dir_ / "stimuli";
    p_.blocks = 2;
    p_.seed = 3;
    p_.repeat_dropped_trials = true;
    p_.questionnaire = {{"age", "Age", "number", {}},
                        {"hand", "Hand", "choice", {"left", "right"}}};
    for (const char* e : {"Happy", "Sad"}) {
      const std::string n = std::string(e);
      p_.pairs.push_back({n, n + "_A.mp4", n + "_B.mp4"});
      urls_[n + "_A.mp4"] = "/movies/" + n + "A.mp4";
      urls_[n + "_B.mp4"] = "/movies/" + n + "B.mp4";
    }
  }
  static int Status(const std::function<void()>& f) {
    try {
      f();
    } catch (const WebError& e) {
      return e.status;
    }
    return 200;
  }
  // A trial body answering `t` of `plan` on the left.
  static std::string Answer(long long session, const json& t, int dropped = 0) {
    return json{{"session", session},
                {"trial", t["trial"]},
                {"expression", t["expression"]},
                {"a_left", t["a_left"]},
                {"response", "left"},
                {"rt_s", 0.8},
                {"refreshes_shown", 50},
                {"refreshes_dropped", dropped},
                {"interval_ms_max", 17.0},
                {"work_ms_median", 0.3},
                {"focus_lost", 0}}
        .dump();
  }
  protocol::Protocol p_;
  std::map<std::string, std::string> urls_;
};

}  // namespace facestudy::web
