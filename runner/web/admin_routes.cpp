#include "runner/web/admin_routes.h"

#include "runner/web/crypto.h"
#include "runner/web/page_assets.h"

namespace facestudy::web {

namespace {

constexpr const char* kCookie = "facestudy_admin";

// The value of query parameter `name` in `query` (not decoded: a token is hex).
std::string QueryValue(const std::string& query, const std::string& name) {
  size_t at = 0;
  while (at <= query.size()) {
    const size_t end = std::min(query.find('&', at), query.size());
    const std::string part = query.substr(at, end - at);
    if (part.rfind(name + "=", 0) == 0) return part.substr(name.size() + 1);
    at = end + 1;
  }
  return "";
}

// The value of cookie `name` in a Cookie header ("a=1; b=2").
std::string CookieValue(const std::string& header, const std::string& name) {
  size_t at = 0;
  while (at < header.size()) {
    while (at < header.size() && header[at] == ' ') ++at;
    const size_t end = std::min(header.find(';', at), header.size());
    const std::string part = header.substr(at, end - at);
    if (part.rfind(name + "=", 0) == 0) return part.substr(name.size() + 1);
    at = end + 1;
  }
  return "";
}

HttpReply NoStore(HttpReply r) {
  r.headers.emplace_back("Cache-Control", "no-store");
  return r;
}

}  // namespace

AdminRoutes::AdminRoutes(AdminOptions o, WebStudy& study, SteadyClock clock)
    : o_(std::move(o)),
      study_(study),
      cookie_value_(o_.token.empty() ? "" : HmacSha256Hex(o_.token, "admin-cookie")),
      wrong_(0.1, 10, 100000, std::move(clock)) {}

bool AdminRoutes::IsAdminPath(const std::string& path) {
  return path == "/admin" || path.rfind("/admin/", 0) == 0;
}

HttpReply AdminRoutes::Asset(const std::string& path) const {
  for (const PageAsset& a : PageAssets())
    if (path == a.url) {
      HttpReply r;
      r.body = a.body;
      r.content_type = std::string(a.content_type);
      return NoStore(r);
    }
  return HttpReply::Text(404, "not found");
}

HttpReply AdminRoutes::Handle(const HttpRequest& req, const std::string& client) {
  if (o_.token.empty() || req.method != "GET") return HttpReply::Text(404, "not found");
  const std::string token = req.path == "/admin" ? QueryValue(req.query, "token") : "";
  const std::string cookie = CookieValue(req.Header("cookie"), kCookie);
  if (token.empty() && cookie.empty()) return NoStore(HttpReply::Text(401, "unauthorized"));
  // Every token tried counts (the right one too: an address past its limit learns nothing
  // of the tokens it tries), and every wrong cookie.
  const bool right =
      token.empty() ? SameSecret(cookie, cookie_value_) : SameSecret(token, o_.token);
  if ((!token.empty() || !right) && !wrong_.Allow(client)) {
    HttpReply r = HttpReply::Text(429, "too many admin tokens tried from this address: wait");
    r.headers.emplace_back("Retry-After", "10");
    return NoStore(r);
  }
  if (!right) return NoStore(HttpReply::Text(401, "unauthorized"));
  if (!token.empty()) {  // the token once, for the cookie; the page never keeps it
    HttpReply r = HttpReply::Text(303, "see /admin");
    r.headers.emplace_back("Location", "/admin");
    r.headers.emplace_back("Set-Cookie", std::string(kCookie) + "=" + cookie_value_ +
                                             "; Path=/admin; HttpOnly; SameSite=Strict" +
                                             (o_.secure_cookie ? "; Secure" : ""));
    return NoStore(r);
  }
  if (req.path == "/admin/api/state")
    return NoStore(HttpReply::Owned(200, study_.AdminState(o_.show_results), "application/json"));
  if (req.path == "/admin/export/trials.csv") {
    HttpReply r = HttpReply::Owned(200, study_.ExportTrialsCsv(), "text/csv; charset=utf-8");
    r.headers.emplace_back("Content-Disposition", "attachment; filename=\"trials.csv\"");
    return NoStore(r);
  }
  return Asset(req.path);
}

}  // namespace facestudy::web
