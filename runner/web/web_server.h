#pragma once
// The HTTP side of `facestudy serve` (HttpServer: Boost.Beast): the page, its own static
// files and the study's movies, from memory, and the JSON requests of WebStudy (join,
// session, trial, finish, device, consent).
// Nothing else: every other path is 404, whatever its encoding. Every reply carries a
// Content Security Policy (same origin only), nosniff, no-referrer and DENY framing; API
// replies are not cached. Bodies over 16 KiB (413), chunked or without Content-Length
// (411) are refused before they are read; POSTs must be application/json (415); a movie
// is served whole or by one byte range (multi-range: 416). Rate limits: per client
// address (every request, and joins apart), per session token (API requests), token
// buckets, 429 when empty. A failing store is 503 with Retry-After. The dashboard, behind
// its token, is admin_routes.h.

#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "runner/protocol/protocol.h"
#include "runner/web/rate_limiter.h"

namespace facestudy::web {

struct ServeOptions {
  std::string bind = "127.0.0.1";
  int port = 8080;                // 0: any free port (tests)
  double rate_per_address = 100;  // requests per second, sustained (burst: twice)
  double rate_per_token = 20;     // API requests per second per participant
  double joins_per_address = 2;   // joins per second from one address (burst: ten times)
  int io_threads = 2;             // threads serving connections (none is held by one)
  int max_connections = 4000;     // open at once (capped by the descriptor limit)
  int max_connections_per_address = 512;
  bool quiet = false;  // no line per joined / finished participant
  // Behind a reverse proxy every request comes from the proxy's address: rate-limit by
  // the last address of X-Forwarded-For instead, but only on requests whose peer is one
  // of `trusted_proxies` (from anyone else the header is ignored).
  bool behind_proxy = false;
  std::vector<std::string> trusted_proxies = {"127.0.0.1", "::1"};
  // The experimenter's dashboard (admin_routes.h): its token (empty: no dashboard, every
  // /admin path 404) and whether it shows the choices made so far.
  std::string admin_token;
  bool show_results = false;
  SteadyClock clock;  // the rate limiters' clock (tests); steady_clock::now when empty
  // Where the server's lines go (the library writes none itself): `info` a participant
  // joining or finishing (unless quiet), `problem` what an operator should see (a busy
  // database, a refused second answer, an internal error). Empty: dropped.
  std::function<void(const std::string&)> info, problem;
};

class WebServer {
 public:
  // Checks and loads every movie of `p` (pairs resolved; its catch trials' clips too):
  // H.264, yuv420p, faststart MP4 inside the stimulus folder (a symlink out of it is
  // refused); opens the study; binds the port. Throws InputError naming the movie, the
  // folder or the address in use.
  WebServer(const protocol::Protocol& p, const std::filesystem::path& study, const ServeOptions& o);
  ~WebServer();
  WebServer(const WebServer&) = delete;
  WebServer& operator=(const WebServer&) = delete;

  int port() const;  // the bound port
  // Serves until Stop() (from another thread or a signal watcher); then every
  // acknowledged trial is in the store, which is closed by the destructor.
  void Run();
  void Stop();
  int trials_recorded() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace facestudy::web
