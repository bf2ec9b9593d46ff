#include "runner/web/web_server.h"

#include <algorithm>
#include <boost/asio/ip/address.hpp>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <vector>

#include "facestudy/common/input_error.h"
#include "runner/session/movie_check.h"
#include "runner/web/admin_routes.h"
#include "runner/web/http_server.h"
#include "runner/web/page_assets.h"
#include "runner/web/rate_limiter.h"
#include "runner/web/request_schema.h"
#include "runner/web/web_study.h"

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
  // The largest, which the device check decodes (the heaviest to play).
  std::string heaviest_url() const {
    size_t best = 0;
    for (size_t i = 1; i < bytes.size(); ++i)
      if (bytes[i].size() > bytes[best].size()) best = i;
    return bytes.empty() ? "" : "/movies/" + std::to_string(best) + ".mp4";
  }
};

// Each movie once, as the session's movie check passes it for a browser (H.264 4:2:0 in
// an MP4 whose moov comes first, so that it can be demuxed whole; inside the stimulus
// folder once links are resolved): the design's and the catch trials' (ShownPairs).
Movies LoadMovies(const protocol::Protocol& p) {
  Movies m;
  const session::CheckedMovies checked = session::CheckMovies(p, session::Viewer::kBrowser);
  // Numbered in the pairs' order, as they always were; the catch trials' new clips after.
  for (const protocol::Pair* pair : session::ShownPairs(p))
    for (const std::string& movie : pair->movies()) {
      if (m.urls.count(movie)) continue;
      std::ifstream in(checked.movies.at(movie).path, std::ios::binary);
      m.urls[movie] = "/movies/" + std::to_string(m.bytes.size()) + ".mp4";
      m.bytes.emplace_back(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    }
  return m;
}

// The address a rate limit counts: the peer's or, for a request that a trusted proxy
// forwarded, the last hop of X-Forwarded-For (the address that proxy saw) when it is an
// IP address.
std::string ClientAddress(const HttpRequest& req, const ServeOptions& o) {
  if (!o.behind_proxy || std::find(o.trusted_proxies.begin(), o.trusted_proxies.end(), req.peer) ==
                             o.trusted_proxies.end())
    return req.peer;
  const std::string forwarded = req.Header("x-forwarded-for");
  const size_t comma = forwarded.rfind(',');
  std::string last = comma == std::string::npos ? forwarded : forwarded.substr(comma + 1);
  last.erase(0, last.find_first_not_of(" \t"));
  last.erase(last.find_last_not_of(" \t") + 1);
  boost::system::error_code ec;
  const auto ip = boost::asio::ip::make_address(last, ec);
  return ec ? req.peer : ip.to_string();
}

std::string BearerToken(const HttpRequest& req) {
  const std::string h = req.Header("authorization");
  return h.rfind("Bearer ", 0) == 0 ? h.substr(7) : std::string();
}

// "/movies/<n>.mp4" with n of 1 to 6 digits: n; else -1.
long MovieIndex(std::string_view path) {
  constexpr std::string_view prefix = "/movies/", suffix = ".mp4";
  if (path.size() <= prefix.size() + suffix.size() || path.substr(0, prefix.size()) != prefix ||
      path.substr(path.size() - suffix.size()) != suffix)
    return -1;
  const std::string_view digits =
      path.substr(prefix.size(), path.size() - prefix.size() - suffix.size());
  if (digits.empty() || digits.size() > 6 ||
      !std::all_of(digits.begin(), digits.end(), [](char c) { return c >= '0' && c <= '9'; }))
    return -1;
  return std::stol(std::string(digits));
}

// "/api/<name>" for the requests of WebStudy: name; else "".
std::string ApiName(std::string_view path) {
  for (const char* name : {"join", "session", "trial", "finish", "device", "consent"})
    if (path == std::string("/api/") + name) return name;
  return {};
}

void CheckOptions(const ServeOptions& o) {
  for (const std::string& proxy : o.trusted_proxies) {
    boost::system::error_code ec;
    boost::asio::ip::make_address(proxy, ec);
    if (ec) throw InputError(proxy, 0, "ServeOptions::trusted_proxies: not an IP address");
  }
}

}  // namespace

struct WebServer::Impl {
  Impl(const protocol::Protocol& p, const fs::path& study_dir, const ServeOptions& o)
      : options(o),
        movies(LoadMovies(p)),
        study(p, study_dir, movies.urls, o.problem),
        per_address(o.rate_per_address, 2 * o.rate_per_address, 100000, o.clock),
        per_token(o.rate_per_token, 2 * o.rate_per_token, 100000, o.clock),
        joins_per_address(o.joins_per_address, 10 * o.joins_per_address, 100000, o.clock),
        admin({o.admin_token, o.show_results, o.behind_proxy}, study, o.clock),
        server(o.bind, o.port, Limits(o), Handlers(), o.io_threads, 2) {
    study.SetDeviceClip(movies.heaviest_url());
  }
  static HttpLimits Limits(const ServeOptions& o) {
    HttpLimits l;
    l.max_body_bytes = kMaxBodyBytes;
    l.max_connections = o.max_connections;
    l.max_connections_per_address = o.max_connections_per_address;
    if (o.behind_proxy) l.uncapped_peers = o.trusted_proxies;
    return l;
  }
  HttpHandlers Handlers();
  HttpReply Handle(const HttpRequest& req);
  HttpReply Api(const std::string& name, const HttpRequest& req);
  HttpReply ApiReply(const std::string& name, const HttpRequest& req);

  ServeOptions options;
  Movies movies;
  WebStudy study;
  RateLimiter per_address, per_token, joins_per_address;
  AdminRoutes admin;
  HttpServer server;  // last: its threads go before what they use
};

HttpReply WebServer::Impl::Api(const std::string& name, const HttpRequest& req) {
  HttpReply reply = ApiReply(name, req);
  reply.headers.emplace_back("Cache-Control", "no-store");
  return reply;
}

// One API request: the reply, or the refusal. A store that fails (locked past its busy
// timeout, full, an I/O error) is the server's trouble, not the participant's: 503 with
// Retry-After, which the page retries, and the full message (with the database's path)
// only in the server's log.
HttpReply WebServer::Impl::ApiReply(const std::string& name, const HttpRequest& req) {
  if (req.Header("content-type").rfind("application/json", 0) != 0)
    return HttpReply::Text(415, "requests must be application/json");
  const std::string token = BearerToken(req);
  if (name != "join" && !per_token.Allow(token.substr(0, 200)))
    return HttpReply::Text(429, "too many requests for this session: slow down");
  try {
    std::string reply;
    if (name == "join")
      reply = study.Join(req.body);
    else if (name == "session")
      reply = study.StartSession(token, req.body);
    else if (name == "trial")
      reply = study.Trial(token, req.body);
    else if (name == "device")
      reply = study.Device(token, req.body);
    else if (name == "consent")
      reply = study.Consent(token, req.body);
    else
      reply = study.Finish(token, req.body);
    if (!options.quiet && (name == "join" || name == "finish")) {
      const std::string who =
          name == "join" ? nlohmann::json::parse(reply).at("participant").get<std::string>()
                         : study.Participant(token);
      if (options.info) options.info(who + (name == "join" ? " joined" : " finished"));
    }
    return HttpReply::Owned(200, std::move(reply), "application/json");
  } catch (const WebError& e) {
    return HttpReply::Text(e.status, e.what());
  } catch (const InputError& e) {
    if (e.problem().rfind("sqlite:", 0) == 0) {
      if (options.problem) options.problem(name + " failed (will be retried): " + e.what());
      HttpReply r = HttpReply::Text(503, "the study's database is busy: retry shortly");
      r.headers.emplace_back("Retry-After", "1");
      return r;
    }
    return HttpReply::Text(409, e.problem());  // the store refused it (a plan that does not match)
  }
}

HttpHandlers WebServer::Impl::Handlers() {
  HttpHandlers h;
  h.handle = [this](const HttpRequest& req) { return Handle(req); };
  h.is_slow = [](const HttpRequest& req) {  // what reads or writes the store
    return req.method == "POST" || req.path == "/admin/api/state" ||
           req.path == "/admin/export/trials.csv";
  };
  h.on_internal_error = options.problem;
  h.default_headers = {{"Content-Security-Policy", kCsp},
                       {"X-Content-Type-Options", "nosniff"},
                       {"Referrer-Policy", "no-referrer"},
                       {"X-Frame-Options", "DENY"},
                       {"Cross-Origin-Opener-Policy", "same-origin"},
                       {"Cross-Origin-Resource-Policy", "same-origin"}};
  return h;
}

HttpReply WebServer::Impl::Handle(const HttpRequest& req) {
  const std::string client = ClientAddress(req, options);
  if (!per_address.Allow(client)) {
    HttpReply r = HttpReply::Text(429, "too many requests from this address: slow down");
    r.headers.emplace_back("Retry-After", "1");
    return r;
  }
  if (AdminRoutes::IsAdminPath(req.path)) return admin.Handle(req, client);
  if (req.method == "GET") {
    for (const PageAsset& a : PageAssets())
      if (req.path == a.url) {
        HttpReply r;
        r.body = a.body;
        r.content_type = std::string(a.content_type);
        r.headers.emplace_back("Cache-Control", "no-cache");
        return r;
      }
    const std::string blind = study.MovieOfBlindUrl(req.path);  // a MUSHRA trial's hidden clip
    const long n = MovieIndex(blind.empty() ? req.path : blind);
    if (n >= 0 && static_cast<size_t>(n) < movies.bytes.size()) {
      HttpReply r;
      r.body = movies.bytes[static_cast<size_t>(n)];
      r.content_type = "video/mp4";
      r.ranges = true;
      r.headers.emplace_back("Cache-Control", "private, max-age=3600");
      return r;
    }
  } else if (req.method == "POST") {
    if (const std::string name = ApiName(req.path); !name.empty()) {
      if (name == "join" && !joins_per_address.Allow(client)) {
        HttpReply r = HttpReply::Text(429, "too many joins from this address: slow down");
        r.headers.emplace_back("Retry-After", "2");
        r.headers.emplace_back("Cache-Control", "no-store");
        return r;
      }
      return Api(name, req);
    }
  }
  return HttpReply::Text(404, "not found");
}

WebServer::WebServer(const protocol::Protocol& p, const fs::path& study, const ServeOptions& o)
    : impl_((CheckOptions(o), std::make_unique<Impl>(p, study, o))) {}

WebServer::~WebServer() = default;

int WebServer::port() const {
  return impl_->server.port();
}

void WebServer::Run() {
  impl_->server.Run();
}

void WebServer::Stop() {
  impl_->server.Stop();
}

int WebServer::trials_recorded() const {
  return impl_->study.trials_recorded();
}

}  // namespace facestudy::web
