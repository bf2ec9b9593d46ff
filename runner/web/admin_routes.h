#pragma once
// The experimenter's dashboard behind `facestudy serve`'s admin token: /admin (the page),
// /admin/admin.js and .css, /admin/api/state (WebStudy::AdminState, JSON) and
// /admin/export/trials.csv (the study's trials so far, as `facestudy export` derives them).
//
// Access: GET /admin?token=T with the server's token (compared in constant time) sets an
// HttpOnly, SameSite=Strict cookie holding HMAC(token, "admin-cookie") (never the token)
// and redirects (303) to /admin, so no page keeps the token in its URL. Every admin
// request then needs that cookie; without it, 401 and one line. Every token tried, and
// every wrong cookie, counts against its address: 10 at once, then one per 10 s (429
// past that, for the right token too). Nothing here writes a log line.

#include <optional>
#include <string>

#include "runner/web/http_server.h"
#include "runner/web/rate_limiter.h"
#include "runner/web/web_study.h"

namespace facestudy::web {

struct AdminOptions {
  std::string token;           // empty: no dashboard (every /admin path is 404)
  bool show_results = false;   // the dashboard shows the choices made so far
  bool secure_cookie = false;  // the cookie only over HTTPS (behind a TLS proxy)
};

class AdminRoutes {
 public:
  AdminRoutes(AdminOptions o, WebStudy& study, SteadyClock clock = {});
  // Whether `path` is one of the dashboard's (/admin and below).
  static bool IsAdminPath(const std::string& path);
  // The reply to an admin request from `client` (the rate-limited address).
  HttpReply Handle(const HttpRequest& req, const std::string& client);

 private:
  HttpReply Asset(const std::string& path) const;
  AdminOptions o_;
  WebStudy& study_;
  std::string cookie_value_;
  RateLimiter wrong_;
};

}  // namespace facestudy::web
