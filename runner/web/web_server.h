#pragma once
// The HTTP side of `facestudy serve` (cpp-httplib): the page, its own static files and
// the study's movies, from memory, and the four JSON requests of WebStudy. Nothing else:
// every other path is 404, whatever its encoding. Every reply carries a Content Security
// Policy (same origin only), nosniff, no-referrer and DENY framing; API replies are not
// cached. Bodies over 16 KiB are refused before they are read whole (413); POSTs must be
// application/json (415). Rate limits: per client address (every request) and per
// session token (API requests), token buckets, 429 when empty. No admin endpoint.

#include <filesystem>
#include <memory>
#include <string>

#include "runner/protocol/protocol.h"

namespace facestudy::web {

struct ServeOptions {
  std::string bind = "127.0.0.1";
  int port = 8080;                // 0: any free port (tests)
  double rate_per_address = 100;  // requests per second, sustained (burst: twice)
  double rate_per_token = 20;     // API requests per second per participant
  int threads = 64;               // connections served at once (keep-alive holds one)
  bool quiet = false;             // no line per joined / finished participant
  // Behind a reverse proxy every request comes from the proxy's address: rate-limit by
  // the last address of X-Forwarded-For instead (which the proxy sets).
  bool behind_proxy = false;
};

class WebServer {
 public:
  // Checks and loads every movie of `p` (pairs resolved): H.264, yuv420p, faststart MP4
  // inside the stimulus folder (a symlink out of it is refused); opens the study; binds
  // the port. Throws InputError naming the movie, the folder or the address in use.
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
