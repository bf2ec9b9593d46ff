// facestudy serve: the protocol in participants' browsers, into the study's store.
#include <unistd.h>

#include <cstdio>

#include "cmd/commands.h"
#include "runner/catch_movies/catch_movies.h"
#include "runner/web/serve_study.h"

namespace facestudy::cli {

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
  auto o = std::make_shared<web::ServeStudyOptions>();
  cmd->add_option("--protocol", o->protocol, "Protocol TOML")->required();
  cmd->add_option("--study", o->study, "Study folder (study.sqlite, web_secret)")->required();
  cmd->add_option("--stimuli", o->stimuli, "Stimulus set (default: the protocol's)");
  cmd->add_option("--bind", o->server.bind, "Address to listen on (a reverse proxy's upstream)")
      ->capture_default_str();
  cmd->add_option("--port", o->server.port, "Port")
      ->check(WholeNumber(1, 65535))
      ->capture_default_str();
  cmd->add_option("--rate-per-address", o->server.rate_per_address,
                  "Requests per second from one address (bursts of twice as many)")
      ->check(FiniteNumber() & CLI::Range(1.0, 1e6))
      ->capture_default_str();
  cmd->add_option("--rate-per-session", o->server.rate_per_token,
                  "API requests per second from one participant's page")
      ->check(FiniteNumber() & CLI::Range(1.0, 1e6))
      ->capture_default_str();
  cmd->add_option("--joins-per-address", o->server.joins_per_address,
                  "Joins per second from one address (bursts of ten times as many)")
      ->check(FiniteNumber() & CLI::Range(0.01, 1e6))
      ->capture_default_str();
  cmd->add_option("--threads", o->server.io_threads,
                  "Threads serving connections (an idle connection holds none)")
      ->check(WholeNumber(1, 64))
      ->capture_default_str();
  cmd->add_option("--max-connections", o->server.max_connections, "Connections open at once")
      ->check(WholeNumber(16, 1000000))
      ->capture_default_str();
  cmd->add_option("--max-connections-per-address", o->server.max_connections_per_address,
                  "Connections open at once from one address")
      ->check(WholeNumber(1, 1000000))
      ->capture_default_str();
  cmd->add_flag("--quiet", o->server.quiet, "No line per participant joining or finishing");
  cmd->add_flag("--behind-proxy", o->server.behind_proxy,
                "Rate-limit by the X-Forwarded-For address a TLS reverse proxy sets (only "
                "with --bind 127.0.0.1 behind that proxy)");
  cmd->add_option("--trusted-proxy", o->server.trusted_proxies,
                  "With --behind-proxy: the proxy's address, whose X-Forwarded-For is believed "
                  "(repeatable; default 127.0.0.1 and ::1)")
      ->take_all();
  cmd->add_option("--admin-token-file", o->admin_token_file,
                  "The dashboard's token, from this file (default: a new one, in "
                  "<study>/admin_token)");
  cmd->add_flag("--show-results", o->server.show_results,
                "The dashboard shows the choices made so far (hidden by default)");
  cmd->callback([o] {
    LogToConsole(o->server);
    o->prepare_movies = [](const protocol::Protocol& p) {
      return catch_movies::MakeCatchMovies(p).Notes();  // the catch trials' movies
    };
    const web::ServeSummary s = web::ServeStudy(*o, [](const web::ServeSummary& listening) {
      std::printf("%s\n", listening.ListeningLine().c_str());
      // The token only to a terminal: a log (a file, a pipe) never holds it.
      std::printf("%s\n", listening.DashboardLine(::isatty(STDOUT_FILENO) == 1).c_str());
      std::fflush(stdout);
    });
    std::printf("%s\n", s.BriefReport().c_str());
  });
}

}  // namespace facestudy::cli
