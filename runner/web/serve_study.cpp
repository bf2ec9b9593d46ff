#include "runner/web/serve_study.h"

#include <fstream>

#include "facestudy/common/input_error.h"
#include "runner/web/crypto.h"
#include "runner/web/private_file.h"

#include "runner/protocol/protocol.h"
#include "runner/store/study_folder.h"
#include "runner/web/browser_timing.h"
#include "runner/web/stop_signals.h"

namespace facestudy::web {

std::string ServeSummary::ListeningLine() const {
  return "serving " + study_name + " (" + std::to_string(pairs) + " trials a block) on http://" +
         bind + ":" + std::to_string(port) + "/?participant=ID  (Ctrl-C stops)";
}

std::string ServeSummary::BriefReport() const {
  return "stopped: " + std::to_string(trials_recorded) +
         " trials recorded in this run, all committed to " + database.string();
}

std::string ServeSummary::DashboardLine(bool with_token) const {
  const std::string url = "http://" + bind + ":" + std::to_string(port) + "/admin?token=";
  if (with_token) return "dashboard: " + url + admin_token;
  return "dashboard: " + url + "... (the token is in " + admin_token_file.string() + ")";
}

namespace {

// The dashboard's token of `o` (ServeStudyOptions::admin_token_file) and its file.
std::pair<std::string, std::filesystem::path> AdminToken(const ServeStudyOptions& o) {
  if (!o.server.admin_token.empty()) return {o.server.admin_token, o.admin_token_file};
  if (!o.admin_token_file.empty()) {
    std::ifstream in(o.admin_token_file);
    std::string token;
    if (!in || !std::getline(in, token))
      throw InputError(o.admin_token_file.string(), 0, "cannot read the admin token");
    while (!token.empty() && (token.back() == '\r' || token.back() == ' ')) token.pop_back();
    if (token.size() < 32 || token.size() > 256 ||
        token.find_first_not_of(
            "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789_-") !=
            std::string::npos)
      throw InputError(o.admin_token_file.string(), 1,
                       "the admin token must be 32 to 256 letters, digits, _ or - (it goes "
                       "into a URL as it is)");
    return {token, o.admin_token_file};
  }
  const std::string token = RandomHex(16);
  const std::filesystem::path file = o.study / "admin_token";
  WritePrivateFile(file, token + "\n");
  return {token, file};
}

}  // namespace

ServeSummary ServeStudy(const ServeStudyOptions& options,
                        const std::function<void(const ServeSummary&)>& listening) {
  protocol::Protocol p = protocol::ReadProtocol(options.protocol);
  CheckBrowserTiming(p);
  protocol::ResolvePairs(p, options.stimuli);
  if (options.prepare_movies)
    for (const std::string& line : options.prepare_movies(p))
      if (options.server.info) options.server.info(line);
  store::PrepareWritableStudy(options.study);
  ServeOptions server_options = options.server;
  const auto [token, token_file] = AdminToken(options);
  server_options.admin_token = token;
  StopSignals signals;  // before the server's threads start: they inherit the mask
  WebServer server(p, options.study, server_options);
  ServeSummary s;
  s.study_name = p.name;
  s.pairs = p.pairs.size();
  s.bind = options.server.bind;
  s.port = server.port();
  s.database = options.study / "study.sqlite";
  s.admin_token = token;
  s.admin_token_file = token_file;
  if (listening) listening(s);
  s.stop_signal = signals.Run([&server] { server.Run(); }, [&server] { server.Stop(); });
  s.trials_recorded = server.trials_recorded();
  return s;
}

}  // namespace facestudy::web
