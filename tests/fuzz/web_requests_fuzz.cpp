// libFuzzer target: the request handlers of `facestudy serve` (WebStudy), which take
// bodies from the open internet. The first byte picks the request (join, session, trial,
// finish) and whether it carries a valid token; the rest is the body. Only WebError (a
// 4xx) may come out; the study lives in /dev/shm (or /tmp) for the run.
#include <unistd.h>

#include <filesystem>
#include <string>

#include "facestudy/common/input_error.h"
#include "runner/protocol/protocol.h"
#include "runner/web/web_study.h"

namespace {

facestudy::web::WebStudy& Study(std::string* token) {
  static std::string t;
  static facestudy::web::WebStudy* study = [] {
    namespace fs = std::filesystem;
    const fs::path base = fs::exists("/dev/shm") ? "/dev/shm" : "/tmp";
    const fs::path dir = base / ("facestudy_fuzz_web_" + std::to_string(::getpid()));
    fs::remove_all(dir);
    facestudy::protocol::Protocol p;
    p.file = dir / "p.toml";
    p.stimuli = dir;
    p.name = "fuzz";
    p.blocks = 2;
    p.repeat_dropped_trials = true;
    p.online.repeat_focus_lost = true;
    p.questionnaire = {{"age", "Age", "number", {}}, {"hand", "Hand", "choice", {"l", "r"}}};
    p.pairs = {{"Happy", "h_a.mp4", "h_b.mp4"}, {"Sad", "s_a.mp4", "s_b.mp4"}};
    const std::map<std::string, std::string> urls{{"h_a.mp4", "/movies/0.mp4"},
                                                  {"h_b.mp4", "/movies/1.mp4"},
                                                  {"s_a.mp4", "/movies/2.mp4"},
                                                  {"s_b.mp4", "/movies/3.mp4"}};
    auto* s = new facestudy::web::WebStudy(p, dir / "study", urls);
    t = s->TokenFor(s->Pseudonym("fuzzer"));
    s->Join(R"({"participant":"fuzzer"})");
    return s;
  }();
  *token = t;
  return *study;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size < 1) return 0;
  std::string token;
  facestudy::web::WebStudy& study = Study(&token);
  const std::string body(reinterpret_cast<const char*>(data + 1), size - 1);
  if (data[0] & 4) token = body.substr(0, 80);  // a forged token
  try {
    switch (data[0] & 3) {
      case 0:
        study.Join(body);
        break;
      case 1:
        study.StartSession(token, body);
        break;
      case 2:
        study.Trial(token, body);
        break;
      default:
        study.Finish(token, body);
        break;
    }
  } catch (const facestudy::web::WebError&) {
  } catch (const facestudy::InputError&) {  // the store refused it: the server's 409
  }
  return 0;
}
