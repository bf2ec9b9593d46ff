#include "runner/web/serve_study.h"

#include "runner/protocol/protocol.h"
#include "runner/store/study_folder.h"
#include "runner/web/browser_timing.h"
#include "runner/web/stop_signals.h"

namespace facestudy::web {

std::string ServeSummary::ListeningLine() const {
  return "serving " + study_name + " (" + std::to_string(pairs) + " pairs) on http://" + bind +
         ":" + std::to_string(port) + "/?participant=ID  (Ctrl-C stops)";
}

std::string ServeSummary::BriefReport() const {
  return "stopped: " + std::to_string(trials_recorded) +
         " trials recorded in this run, all committed to " + database.string();
}

ServeSummary ServeStudy(const ServeStudyOptions& options,
                        const std::function<void(const ServeSummary&)>& listening) {
  protocol::Protocol p = protocol::ReadProtocol(options.protocol);
  CheckBrowserTiming(p);
  protocol::ResolvePairs(p, options.stimuli);
  if (options.prepare_movies)
    for (const std::string& line : options.prepare_movies(p))
      if (options.server.info) options.server.info(line);
  store::PrepareWritableStudy(options.study);
  StopSignals signals;  // before the server's threads start: they inherit the mask
  WebServer server(p, options.study, options.server);
  ServeSummary s;
  s.study_name = p.name;
  s.pairs = p.pairs.size();
  s.bind = options.server.bind;
  s.port = server.port();
  s.database = options.study / "study.sqlite";
  if (listening) listening(s);
  s.stop_signal = signals.Run([&server] { server.Run(); }, [&server] { server.Stop(); });
  s.trials_recorded = server.trials_recorded();
  return s;
}

}  // namespace facestudy::web
