// facestudy serve: the protocol in participants' browsers, into the study's store.
#include <signal.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <thread>

#include "cmd/commands.h"
#include "runner/protocol/protocol.h"
#include "runner/web/browser_timing.h"
#include "runner/web/web_server.h"

namespace facestudy::cli {

namespace fs = std::filesystem;

namespace {

// The server's lines on the console: participants joining and finishing on stdout,
// problems on stderr.
void LogToConsole(web::ServeOptions& o) {
  o.info = [](const std::string& line) {
    std::printf("serve: %s\n", line.c_str());
    std::fflush(stdout);
  };
  o.problem = [](const std::string& line) {
    std::fprintf(stderr, "facestudy: serve: %s\n", line.c_str());
  };
}

}  // namespace

void AddServeCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "serve", "Run the protocol in participants' browsers (HTTP; put TLS in front of it)");
  struct Args {
    std::string protocol, stimuli, study;
    web::ServeOptions o;
  };
  auto a = std::make_shared<Args>();
  cmd->add_option("--protocol", a->protocol, "Protocol TOML")->required();
  cmd->add_option("--study", a->study, "Study folder (study.sqlite, web_secret)")->required();
  cmd->add_option("--stimuli", a->stimuli, "Stimulus set (default: the protocol's)");
  cmd->add_option("--bind", a->o.bind, "Address to listen on (a reverse proxy's upstream)")
      ->capture_default_str();
  cmd->add_option("--port", a->o.port, "Port")->check(WholeNumber(1, 65535))->capture_default_str();
  cmd->add_option("--rate-per-address", a->o.rate_per_address,
                  "Requests per second from one address (bursts of twice as many)")
      ->check(FiniteNumber() & CLI::Range(1.0, 1e6))
      ->capture_default_str();
  cmd->add_option("--rate-per-session", a->o.rate_per_token,
                  "API requests per second from one participant's page")
      ->check(FiniteNumber() & CLI::Range(1.0, 1e6))
      ->capture_default_str();
  cmd->add_option("--joins-per-address", a->o.joins_per_address,
                  "Joins per second from one address (bursts of ten times as many)")
      ->check(FiniteNumber() & CLI::Range(0.01, 1e6))
      ->capture_default_str();
  cmd->add_option("--threads", a->o.io_threads,
                  "Threads serving connections (an idle connection holds none)")
      ->check(WholeNumber(1, 64))
      ->capture_default_str();
  cmd->add_option("--max-connections", a->o.max_connections, "Connections open at once")
      ->check(WholeNumber(16, 1000000))
      ->capture_default_str();
  cmd->add_option("--max-connections-per-address", a->o.max_connections_per_address,
                  "Connections open at once from one address")
      ->check(WholeNumber(1, 1000000))
      ->capture_default_str();
  cmd->add_flag("--quiet", a->o.quiet, "No line per participant joining or finishing");
  cmd->add_flag("--behind-proxy", a->o.behind_proxy,
                "Rate-limit by the X-Forwarded-For address a TLS reverse proxy sets (only "
                "with --bind 127.0.0.1 behind that proxy)");
  cmd->add_option("--trusted-proxy", a->o.trusted_proxies,
                  "With --behind-proxy: the proxy's address, whose X-Forwarded-For is believed "
                  "(repeatable; default 127.0.0.1 and ::1)")
      ->take_all();
  cmd->callback([a] {
    protocol::Protocol p = protocol::ReadProtocol(a->protocol);
    web::CheckBrowserTiming(p);
    protocol::ResolvePairs(p, a->stimuli);
    CheckWritableStudy(a->study);
    // SIGINT and SIGTERM go to one watcher thread (every thread started from here on
    // inherits the mask), which stops the server: trials are committed before their
    // reply, so stopping loses nothing.
    sigset_t stop_signals;
    sigemptyset(&stop_signals);
    sigaddset(&stop_signals, SIGINT);
    sigaddset(&stop_signals, SIGTERM);
    pthread_sigmask(SIG_BLOCK, &stop_signals, nullptr);
    LogToConsole(a->o);
    web::WebServer server(p, a->study, a->o);
    std::printf("serving %s (%zu pairs) on http://%s:%d/?participant=ID  (Ctrl-C stops)\n",
                p.name.c_str(), p.pairs.size(), a->o.bind.c_str(), server.port());
    std::fflush(stdout);
    std::thread watcher([&server, stop_signals] {
      int sig = 0;
      sigwait(&stop_signals, &sig);
      server.Stop();
    });
    server.Run();
    pthread_kill(watcher.native_handle(), SIGTERM);  // when Run ended for another reason
    watcher.join();
    std::printf("stopped: %d trials recorded in this run, all committed to %s\n",
                server.trials_recorded(), (fs::path(a->study) / "study.sqlite").c_str());
  });
}

}  // namespace facestudy::cli
