#include "runner/web/web_server.h"

#include <arpa/inet.h>
#include <httplib.h>
#include <netinet/in.h>
#include <sys/socket.h>

#include <cstdio>
#include <fstream>
#include <iterator>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <vector>

#include "facestudy/common/input_error.h"
#include "runner/web/page_assets.h"
#include "runner/web/rate_limiter.h"
#include "runner/web/request_schema.h"
#include "runner/web/web_study.h"
#include "stimuli/video/h264_writer.h"

namespace facestudy::web {

namespace fs = std::filesystem;

namespace {

// Same origin only; blob: for nothing, data: images for the canvas read-back; inline
// styles and scripts refused.
const char* kCsp =
    "default-src 'none'; script-src 'self'; style-src 'self'; img-src 'self' data:; "
    "connect-src 'self'; media-src 'self'; base-uri 'none'; form-action 'self'; "
    "frame-ancestors 'none'";

struct Movies {
  std::map<std::string, std::string> urls;  // movie (relative path) -> "/movies/<n>.mp4"
  std::vector<std::string> bytes;           // by n
};

// Each movie once: inside the stimulus folder after resolving links, and decodable by a
// browser (H.264 4:2:0 in an MP4 whose moov comes first, so that it can be demuxed whole).
Movies LoadMovies(const protocol::Protocol& p) {
  Movies m;
  const fs::path root = fs::canonical(p.stimuli);
  for (const auto& pair : p.pairs)
    for (const std::string& movie : {pair.movie_a, pair.movie_b}) {
      if (m.urls.count(movie)) continue;
      const fs::path path = p.stimuli / movie;
      const fs::path real = fs::canonical(path);
      const auto rel = real.lexically_relative(root);
      if (rel.empty() || *rel.begin() == "..")
        throw InputError(path.string(), 0, "leads out of the stimulus folder (a link): refused");
      const video::MovieInfo info = video::ProbeMovie(real);
      std::string problem;
      if (info.codec != "h264")
        problem = "is " + info.codec + ", not H.264";
      else if (info.pixel_format != "yuv420p")
        problem = "is H.264 " + info.pixel_format + ", which browsers do not decode (need yuv420p)";
      else if (!info.faststart)
        problem = "has its index (moov) after the media: rewrite it with faststart";
      else if (info.frames < 1)
        problem = "has no frames";
      if (!problem.empty())
        throw InputError(path.string(), 0, problem + "; a browser cannot play it in lockstep");
      std::ifstream in(real, std::ios::binary);
      m.urls[movie] = "/movies/" + std::to_string(m.bytes.size()) + ".mp4";
      m.bytes.emplace_back(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    }
  return m;
}

void Fail(httplib::Response& res, int status, const std::string& line) {
  res.status = status;
  res.set_content(line + "\n", "text/plain; charset=utf-8");
}

// The address a rate limit counts: the peer's, or behind a proxy the last hop it names.
std::string ClientAddress(const httplib::Request& req, bool behind_proxy) {
  const std::string forwarded = behind_proxy ? req.get_header_value("X-Forwarded-For") : "";
  if (forwarded.empty()) return req.remote_addr;
  const size_t comma = forwarded.rfind(',');
  std::string last = comma == std::string::npos ? forwarded : forwarded.substr(comma + 1);
  last.erase(0, last.find_first_not_of(' '));
  return last.substr(0, 64);
}

std::string BearerToken(const httplib::Request& req) {
  const std::string h = req.get_header_value("Authorization");
  return h.rfind("Bearer ", 0) == 0 ? h.substr(7) : std::string();
}

// Debian's cpp-httplib listens with a backlog of 5 connections: 200 participants
// connecting at once would see refused or retried SYNs. Linux lets a listening socket's
// backlog be raised by calling listen() again: find the socket bound to `port`.
void RaiseBacklog(int port) {
  for (const auto& entry : fs::directory_iterator("/proc/self/fd")) {
    const int fd = std::atoi(entry.path().filename().c_str());
    int listening = 0;
    socklen_t n = sizeof listening;
    sockaddr_storage addr{};
    socklen_t len = sizeof addr;
    if (getsockopt(fd, SOL_SOCKET, SO_ACCEPTCONN, &listening, &n) != 0 || !listening) continue;
    if (getsockname(fd, reinterpret_cast<sockaddr*>(&addr), &len) != 0) continue;
    const int bound = addr.ss_family == AF_INET
                          ? ntohs(reinterpret_cast<sockaddr_in*>(&addr)->sin_port)
                          : ntohs(reinterpret_cast<sockaddr_in6*>(&addr)->sin6_port);
    if (bound == port) ::listen(fd, SOMAXCONN);
  }
}

// An exact path as cpp-httplib's route pattern (a regular expression).
std::string RegexOf(std::string_view path) {
  std::string r;
  for (const char c : path) {
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '/' && c != '_' && c != '-') r += '\\';
    r += c;
  }
  return r;
}

}  // namespace

struct WebServer::Impl {
  Impl(const protocol::Protocol& p, const fs::path& study, const ServeOptions& o)
      : options(o),
        movies(LoadMovies(p)),
        study(p, study, movies.urls),
        per_address(o.rate_per_address, 2 * o.rate_per_address),
        per_token(o.rate_per_token, 2 * o.rate_per_token) {}
  void Routes();
  void Api(const std::string& name, const httplib::Request& req, httplib::Response& res);

  ServeOptions options;
  Movies movies;
  WebStudy study;
  RateLimiter per_address, per_token;
  httplib::Server server;
  int port = 0;
};

void WebServer::Impl::Api(const std::string& name, const httplib::Request& req,
                          httplib::Response& res) {
  res.set_header("Cache-Control", "no-store");
  const std::string type = req.get_header_value("Content-Type");
  if (type.rfind("application/json", 0) != 0)
    return Fail(res, 415, "requests must be application/json");
  const std::string token = BearerToken(req);
  if (name != "join" && !per_token.Allow(token.substr(0, 200)))
    return Fail(res, 429, "too many requests for this session: slow down");
  try {
    std::string reply;
    if (name == "join")
      reply = study.Join(req.body);
    else if (name == "session")
      reply = study.StartSession(token, req.body);
    else if (name == "trial")
      reply = study.Trial(token, req.body);
    else
      reply = study.Finish(token, req.body);
    res.set_content(reply, "application/json");
    if (!options.quiet && (name == "join" || name == "finish")) {
      const std::string who =
          name == "join" ? nlohmann::json::parse(reply).at("participant").get<std::string>()
                         : study.Participant(token);
      std::printf("serve: %s %s\n", who.c_str(), name == "join" ? "joined" : "finished");
      std::fflush(stdout);
    }
  } catch (const WebError& e) {
    Fail(res, e.status, e.what());
  } catch (const InputError& e) {  // the store refused it (a plan that does not match)
    Fail(res, 409, e.what());
  }
}

void WebServer::Impl::Routes() {
  server.set_payload_max_length(kMaxBodyBytes);
  server.set_keep_alive_timeout(3);
  server.set_keep_alive_max_count(1000);
  server.set_read_timeout(5);
  server.set_write_timeout(10);
  server.set_tcp_nodelay(true);
  const int threads = options.threads;
  server.new_task_queue = [threads] {
    return new httplib::ThreadPool(static_cast<size_t>(threads));
  };
  server.set_default_headers({{"Content-Security-Policy", kCsp},
                              {"X-Content-Type-Options", "nosniff"},
                              {"Referrer-Policy", "no-referrer"},
                              {"X-Frame-Options", "DENY"},
                              {"Cross-Origin-Opener-Policy", "same-origin"},
                              {"Cross-Origin-Resource-Policy", "same-origin"}});
  server.set_pre_routing_handler([this](const httplib::Request& req, httplib::Response& res) {
    if (!per_address.Allow(ClientAddress(req, options.behind_proxy))) {
      res.set_header("Retry-After", "1");
      Fail(res, 429, "too many requests from this address: slow down");
      return httplib::Server::HandlerResponse::Handled;
    }
    return httplib::Server::HandlerResponse::Unhandled;
  });
  server.set_error_handler([](const httplib::Request&, httplib::Response& res) {
    if (res.body.empty()) {
      const char* line = res.status == 404   ? "not found"
                         : res.status == 413 ? "request body too large"
                                             : "bad request";
      Fail(res, res.status, line);
    }
  });
  server.set_exception_handler(
      [](const httplib::Request& req, httplib::Response& res, std::exception_ptr e) {
        std::string what = "unknown";
        try {
          std::rethrow_exception(e);
        } catch (const std::exception& x) {
          what = x.what();
        } catch (...) {
        }
        std::fprintf(stderr, "facestudy: serve: internal error on %s %s: %s\n", req.method.c_str(),
                     req.path.c_str(), what.c_str());
        Fail(res, 500, "internal error");
      });
  for (const PageAsset& a : PageAssets())
    server.Get(RegexOf(a.url), [a](const httplib::Request&, httplib::Response& res) {
      res.set_content(a.body.data(), a.body.size(), std::string(a.content_type).c_str());
      res.set_header("Cache-Control", "no-cache");
    });
  server.Get(R"(/movies/(\d{1,6})\.mp4)",
             [this](const httplib::Request& req, httplib::Response& res) {
               const size_t n = std::stoul(req.matches[1]);
               if (n >= movies.bytes.size()) return Fail(res, 404, "not found");
               res.set_content(movies.bytes[n], "video/mp4");
               res.set_header("Cache-Control", "private, max-age=3600");
             });
  server.Post(R"(/api/(join|session|trial|finish))",
              [this](const httplib::Request& req, httplib::Response& res) {
                Api(req.matches[1], req, res);
              });
}

WebServer::WebServer(const protocol::Protocol& p, const fs::path& study, const ServeOptions& o)
    : impl_(std::make_unique<Impl>(p, study, o)) {
  impl_->Routes();
  if (o.port == 0) {
    impl_->port = impl_->server.bind_to_any_port(o.bind);
    if (impl_->port <= 0) throw InputError(o.bind, 0, "cannot listen on any port");
  } else {
    if (!impl_->server.bind_to_port(o.bind, o.port))
      throw InputError(o.bind + ":" + std::to_string(o.port), 0,
                       "cannot listen: the port is in use (or the address is not this machine's)");
    impl_->port = o.port;
  }
  RaiseBacklog(impl_->port);
}

WebServer::~WebServer() = default;

int WebServer::port() const {
  return impl_->port;
}

void WebServer::Run() {
  impl_->server.listen_after_bind();
}

void WebServer::Stop() {
  impl_->server.stop();
}

int WebServer::trials_recorded() const {
  return impl_->study.trials_recorded();
}

}  // namespace facestudy::web
