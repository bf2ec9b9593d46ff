#pragma once
// A small, strict HTTP/1.1 server for `facestudy serve` (Boost.Beast over Boost.Asio, one
// epoll loop on a few threads): the transport only, with the limits that keep it up
// when the open internet talks to it. It implements GET and POST with a Content-Length
// body, keep-alive, and one byte range per GET; it does not implement TLS (a reverse
// proxy's job), chunked or length-less request bodies (411, before any byte of them is
// read), multi-range requests (416), HTTP/2 or websockets.
//
// Why Beast and not Debian's cpp-httplib 0.11: that library gives each connection a
// thread and reads headers and bodies before any hook can refuse them, with no limit on
// the header count and no deadline on the headers as a whole. Here an idle keep-alive
// connection costs no thread and no polling, and every limit below holds before the
// bytes it limits are buffered.
//
// Limits (HttpLimits): the request line and headers at most `max_header_bytes` and
// `max_header_count` (431), and complete within `header_deadline` of the connection's
// last reply (or its start), else the connection is closed; a body at most
// `max_body_bytes` (413) within `body_deadline`; at most `max_connections` open at
// once and `max_connections_per_address` from one peer address (more are closed at
// accept); at most `max_pending_slow` slow handler calls queued (503 Retry-After: 1).

#include <chrono>
#include <cstddef>
#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace facestudy::web {

struct HttpRequest {
  std::string method;  // "GET", "POST", ...
  std::string path;    // the target up to '?', not decoded
  std::string query;   // after '?', not decoded
  std::string peer;    // the peer's address ("127.0.0.1", "::1")
  std::vector<std::pair<std::string, std::string>> headers;  // names lower-case
  std::string body;
  // The value of header `name` (lower-case), or "" when absent.
  std::string Header(std::string_view name) const;
};

struct HttpReply {
  int status = 200;
  std::string content_type = "text/plain; charset=utf-8";
  std::vector<std::pair<std::string, std::string>> headers;
  std::string owned;      // the body, when the reply owns it
  std::string_view body;  // the body sent: `owned`, or memory that outlives the server
  bool close = false;     // close the connection after this reply
  bool ranges = false;    // a GET body that may be requested by one byte range
  static HttpReply Text(int status, std::string line);
  static HttpReply Owned(int status, std::string body, std::string content_type);
};

struct HttpLimits {
  size_t max_header_bytes = 8 * 1024;
  int max_header_count = 64;
  size_t max_body_bytes = 16 * 1024;
  std::chrono::milliseconds header_deadline{10000};
  std::chrono::milliseconds body_deadline{10000};
  int max_connections = 4000;
  int max_connections_per_address = 512;
  int max_pending_slow = 1024;
  // Peers whose connections max_connections_per_address does not count (a reverse proxy,
  // through which every participant comes).
  std::vector<std::string> uncapped_peers;
};

// Fast handlers run on the I/O threads and must not block (memory only); slow ones (the
// study's store) run on a pool of `slow_threads` and their replies go back to the
// connection. `is_slow(request)` picks, after the headers and body are read.
struct HttpHandlers {
  std::function<HttpReply(const HttpRequest&)> handle;
  std::function<bool(const HttpRequest&)> is_slow;
  std::vector<std::pair<std::string, std::string>> default_headers;  // on every reply
  // Told one line for each handler that threw (the reply is a 500); empty: dropped.
  std::function<void(const std::string&)> on_internal_error;
};

class HttpServer {
 public:
  // Binds `address`:`port` (0: any free port). Throws InputError when it cannot.
  HttpServer(const std::string& address, int port, HttpLimits limits, HttpHandlers handlers,
             int io_threads = 2, int slow_threads = 2);
  ~HttpServer();
  HttpServer(const HttpServer&) = delete;
  HttpServer& operator=(const HttpServer&) = delete;

  int port() const;
  // Serves until Stop(); then no handler runs any more.
  void Run();
  // From any thread, or before Run (which then returns at once).
  void Stop();
  int open_connections() const;

  struct Impl;  // opaque: named here for the connections in http_server.cpp

 private:
  std::unique_ptr<Impl> impl_;
};

// The one byte range of a Range header over a body of `size` bytes: {first, last}
// inclusive. `ok` is false for a range that is not one satisfiable "bytes=" range.
struct ByteRange {
  bool ok = false;
  size_t first = 0, last = 0;
};
ByteRange ParseOneRange(std::string_view header, size_t size);

}  // namespace facestudy::web
