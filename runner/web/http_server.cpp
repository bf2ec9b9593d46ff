#include "runner/web/http_server.h"

#include <sys/resource.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <boost/asio/dispatch.hpp>
#include <boost/asio/ip/tcp.hpp>
#include <boost/asio/post.hpp>
#include <boost/asio/steady_timer.hpp>
#include <boost/asio/strand.hpp>
#include <boost/asio/thread_pool.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>
#include <cctype>
#include <cstdio>
#include <mutex>
#include <optional>
#include <thread>
#include <unordered_map>

#include "facestudy/common/ascii.h"
#include "facestudy/common/input_error.h"

namespace facestudy::web {

namespace beast = boost::beast;
namespace http = beast::http;
namespace net = boost::asio;
using tcp = net::ip::tcp;

std::string HttpRequest::Header(std::string_view name) const {
  for (const auto& [k, v] : headers)
    if (k == name) return v;
  return {};
}

HttpReply HttpReply::Text(int status, std::string line) {
  return Owned(status, std::move(line) + "\n", "text/plain; charset=utf-8");
}

HttpReply HttpReply::Owned(int status, std::string body, std::string content_type) {
  HttpReply r;
  r.status = status;
  r.owned = std::move(body);
  r.content_type = std::move(content_type);
  return r;
}

namespace {

bool AllDigits(std::string_view s) {
  return !s.empty() && s.size() <= 18 &&
         std::all_of(s.begin(), s.end(), [](char c) { return c >= '0' && c <= '9'; });
}

}  // namespace

ByteRange ParseOneRange(std::string_view h, size_t size) {
  while (!h.empty() && (h.front() == ' ' || h.front() == '\t')) h.remove_prefix(1);
  while (!h.empty() && (h.back() == ' ' || h.back() == '\t')) h.remove_suffix(1);
  ByteRange r;
  if (h.rfind("bytes=", 0) != 0 || size == 0) return r;
  h.remove_prefix(6);
  const size_t dash = h.find('-');
  if (dash == std::string_view::npos || h.find(',') != std::string_view::npos) return r;
  const std::string_view a = h.substr(0, dash), b = h.substr(dash + 1);
  if (a.empty()) {  // the last N bytes
    if (!AllDigits(b)) return r;
    const size_t n = std::stoull(std::string(b));
    if (n == 0) return r;
    r = {true, size - std::min(n, size), size - 1};
    return r;
  }
  if (!AllDigits(a) || (!b.empty() && !AllDigits(b))) return r;
  const size_t first = std::stoull(std::string(a));
  const size_t last =
      b.empty() ? size - 1 : std::min<size_t>(std::stoull(std::string(b)), size - 1);
  if (first >= size || last < first) return r;
  return {true, first, last};
}

struct HttpServer::Impl {
  Impl(HttpLimits l, HttpHandlers h, int slow_threads)
      : limits(l), handlers(std::move(h)), acceptor(ioc), slow_pool(std::max(1, slow_threads)) {}
  void Accept();
  bool Admit(const std::string& peer);
  void Release(const std::string& peer);

  HttpLimits limits;
  HttpHandlers handlers;
  int io_threads = 2;
  std::atomic<int> pending_slow{0};
  mutable std::mutex peers_mutex;
  int connections = 0;
  std::unordered_map<std::string, int> per_peer;
  // Declared after what connections use, so that they go first.
  net::io_context ioc;
  tcp::acceptor acceptor;
  std::optional<net::steady_timer> accept_pause;
  net::thread_pool slow_pool;
};

namespace {

// One client connection: read a request's headers (with a deadline), check them, read
// the body, answer, and again while the client keeps the connection alive.
class Connection : public std::enable_shared_from_this<Connection> {
 public:
  Connection(tcp::socket socket, HttpServer::Impl& server, std::string peer)
      : stream_(std::move(socket)),
        server_(server),
        peer_(std::move(peer)),
        buffer_(server.limits.max_header_bytes + server.limits.max_body_bytes + 4096) {}
  ~Connection() { server_.Release(peer_); }
  void Start() {
    net::dispatch(stream_.get_executor(), [self = shared_from_this()] { self->ReadHeader(); });
  }

 private:
  void ReadHeader() {
    parser_.emplace();
    parser_->header_limit(static_cast<std::uint32_t>(server_.limits.max_header_bytes));
    parser_->body_limit(server_.limits.max_body_bytes);
    stream_.expires_after(server_.limits.header_deadline);
    http::async_read_header(stream_, buffer_, *parser_,
                            beast::bind_front_handler(&Connection::OnHeader, shared_from_this()));
  }
  void OnHeader(beast::error_code ec, size_t) {
    if (ec == http::error::header_limit) return Refuse(431, "request headers too large");
    if (ec == http::error::body_limit) return Refuse(413, "request body too large");
    if (ec == http::error::end_of_stream || ec == beast::error::timeout || ec == net::error::eof ||
        ec == net::error::connection_reset || ec == http::error::buffer_overflow)
      return Close();
    if (ec) return Refuse(400, "bad request");
    const auto& req = parser_->get();
    version_ = req.version();
    if (std::distance(req.begin(), req.end()) > server_.limits.max_header_count)
      return Refuse(431, "too many request headers");
    const bool has_length = parser_->content_length().has_value();
    if (req.method() == http::verb::post) {
      if (parser_->chunked())
        return Refuse(411, "chunked request bodies are refused: send Content-Length");
      if (!has_length) return Refuse(411, "a POST needs Content-Length");
    } else if (parser_->chunked() || (has_length && *parser_->content_length() > 0)) {
      return Refuse(400, "a body on a request that takes none");
    }
    if (parser_->is_done()) return Dispatch();
    stream_.expires_after(server_.limits.body_deadline);
    http::async_read(stream_, buffer_, *parser_,
                     beast::bind_front_handler(&Connection::OnBody, shared_from_this()));
  }
  void OnBody(beast::error_code ec, size_t) {
    if (ec == http::error::body_limit) return Refuse(413, "request body too large");
    if (ec == beast::error::timeout || ec == net::error::eof ||
        ec == http::error::partial_message || ec == net::error::connection_reset)
      return Close();
    if (ec) return Refuse(400, "bad request");
    Dispatch();
  }
  void Dispatch();
  void Write(HttpReply reply);
  void Refuse(int status, const std::string& line) {
    HttpReply r = HttpReply::Text(status, line);
    r.close = true;
    Write(std::move(r));
  }
  void Close() {
    beast::error_code ec;
    stream_.socket().shutdown(tcp::socket::shutdown_both, ec);
    stream_.socket().close(ec);
  }
  // After a refusal: stop sending, then read and drop what the client is still sending
  // (at most 256 KiB, for 2 s), so that it reads the refusal instead of a reset.
  void Linger() {
    beast::error_code ec;
    stream_.socket().shutdown(tcp::socket::shutdown_send, ec);
    stream_.expires_after(std::chrono::seconds(2));
    Drain(0);
  }
  void Drain(size_t dropped) {
    if (dropped > 256 * 1024) return Close();
    stream_.async_read_some(net::buffer(drain_),
                            [self = shared_from_this(), dropped](beast::error_code ec, size_t n) {
                              if (ec) return self->Close();
                              self->Drain(dropped + n);
                            });
  }
  HttpReply Call(const HttpRequest& r) {
    try {
      return server_.handlers.handle(r);
    } catch (const std::exception& e) {
      if (server_.handlers.on_internal_error)
        server_.handlers.on_internal_error("internal error on " + r.method + " " + r.path + ": " +
                                           e.what());
      return HttpReply::Text(500, "internal error");
    }
  }

  beast::tcp_stream stream_;
  HttpServer::Impl& server_;
  std::string peer_;
  beast::flat_buffer buffer_;
  std::optional<http::request_parser<http::string_body>> parser_;
  unsigned version_ = 11;
  bool keep_alive_ = false;
  std::string range_;
  HttpReply reply_;
  std::array<char, 4096> drain_{};
  http::response<http::span_body<const char>> res_;
};

void Connection::Dispatch() {
  auto& req = parser_->get();
  HttpRequest r;
  r.method = std::string(req.method_string());
  const std::string_view target(req.target().data(), req.target().size());
  const size_t q = target.find('?');
  r.path = std::string(target.substr(0, q));
  if (q != std::string_view::npos) r.query = std::string(target.substr(q + 1));
  r.peer = peer_;
  for (const auto& f : req) {
    std::string name = AsciiLower(std::string(f.name_string()));
    r.headers.emplace_back(std::move(name), std::string(f.value()));
  }
  r.body = std::move(req.body());
  keep_alive_ = req.keep_alive();
  range_ = r.Header("range");
  if (!server_.handlers.is_slow || !server_.handlers.is_slow(r)) return Write(Call(r));
  if (server_.pending_slow.fetch_add(1) >= server_.limits.max_pending_slow) {
    server_.pending_slow.fetch_sub(1);
    HttpReply busy = HttpReply::Text(503, "the server is busy: retry shortly");
    busy.headers.emplace_back("Retry-After", "1");
    return Write(std::move(busy));
  }
  net::post(server_.slow_pool, [self = shared_from_this(), r = std::move(r)]() mutable {
    HttpReply reply = self->Call(r);
    self->server_.pending_slow.fetch_sub(1);
    net::post(self->stream_.get_executor(),
              [self, reply = std::move(reply)]() mutable { self->Write(std::move(reply)); });
  });
}

void Connection::Write(HttpReply reply) {
  reply_ = std::move(reply);
  std::string_view body = reply_.owned.empty() ? reply_.body : std::string_view(reply_.owned);
  res_ = {};
  if (reply_.ranges && reply_.status == 200) {
    res_.set(http::field::accept_ranges, "bytes");
    if (!range_.empty()) {
      const ByteRange br = ParseOneRange(range_, body.size());
      const std::string size = std::to_string(body.size());
      if (!br.ok) {
        reply_.status = 416;
        res_.set(http::field::content_range, "bytes */" + size);
        body = {};
      } else {
        reply_.status = 206;
        res_.set(http::field::content_range,
                 "bytes " + std::to_string(br.first) + "-" + std::to_string(br.last) + "/" + size);
        body = body.substr(br.first, br.last - br.first + 1);
      }
    }
  }
  res_.result(static_cast<unsigned>(reply_.status));
  res_.version(version_);
  for (const auto& [k, v] : server_.handlers.default_headers) res_.set(k, v);
  res_.set(http::field::content_type, reply_.content_type);
  for (const auto& [k, v] : reply_.headers) res_.set(k, v);
  res_.body() = beast::span<const char>(body.data(), body.size());
  const bool close = reply_.close || !keep_alive_;
  res_.keep_alive(!close);
  res_.prepare_payload();
  stream_.expires_after(std::chrono::seconds(30));
  http::async_write(stream_, res_,
                    [self = shared_from_this(), close](beast::error_code ec, size_t) {
                      if (ec) return self->Close();
                      if (close) return self->reply_.close ? self->Linger() : self->Close();
                      self->ReadHeader();
                    });
}

}  // namespace

bool HttpServer::Impl::Admit(const std::string& peer) {
  const bool capped = std::find(limits.uncapped_peers.begin(), limits.uncapped_peers.end(), peer) ==
                      limits.uncapped_peers.end();
  std::lock_guard<std::mutex> lock(peers_mutex);
  int& mine = per_peer[peer];
  if (connections >= limits.max_connections ||
      (capped && mine >= limits.max_connections_per_address)) {
    if (mine == 0) per_peer.erase(peer);
    return false;
  }
  ++connections;
  ++mine;
  return true;
}

void HttpServer::Impl::Release(const std::string& peer) {
  std::lock_guard<std::mutex> lock(peers_mutex);
  --connections;
  if (auto it = per_peer.find(peer); it != per_peer.end() && --it->second <= 0) per_peer.erase(it);
}

void HttpServer::Impl::Accept() {
  acceptor.async_accept(net::make_strand(ioc), [this](beast::error_code ec, tcp::socket s) {
    if (ec == net::error::operation_aborted || !acceptor.is_open()) return;
    if (ec) {  // out of descriptors, for instance: pause instead of spinning
      accept_pause.emplace(ioc, std::chrono::milliseconds(50));
      accept_pause->async_wait([this](beast::error_code) { Accept(); });
      return;
    }
    beast::error_code peer_ec;
    const auto endpoint = s.remote_endpoint(peer_ec);
    if (!peer_ec) {
      std::string peer = endpoint.address().to_string();
      if (Admit(peer)) {
        std::make_shared<Connection>(std::move(s), *this, std::move(peer))->Start();
      } else {
        s.close(peer_ec);
      }
    }
    Accept();
  });
}

HttpServer::HttpServer(const std::string& address, int port, HttpLimits limits,
                       HttpHandlers handlers, int io_threads, int slow_threads)
    : impl_(std::make_unique<Impl>(limits, std::move(handlers), slow_threads)) {
  impl_->io_threads = std::max(1, io_threads);
  // Every connection is a descriptor: use all the process may have, and keep 64 spare.
  rlimit nofile{};
  if (getrlimit(RLIMIT_NOFILE, &nofile) == 0 && nofile.rlim_cur < nofile.rlim_max) {
    nofile.rlim_cur = nofile.rlim_max;
    setrlimit(RLIMIT_NOFILE, &nofile);
  }
  if (getrlimit(RLIMIT_NOFILE, &nofile) == 0 && nofile.rlim_cur != RLIM_INFINITY)
    impl_->limits.max_connections =
        static_cast<int>(std::min<rlim_t>(static_cast<rlim_t>(impl_->limits.max_connections),
                                          std::max<rlim_t>(nofile.rlim_cur, 128) - 64));
  beast::error_code ec;
  const auto ip = net::ip::make_address(address, ec);
  if (ec) throw InputError(address, 0, "not an IP address to listen on");
  const tcp::endpoint endpoint(ip, static_cast<unsigned short>(port));
  auto& a = impl_->acceptor;
  a.open(endpoint.protocol(), ec);
  if (!ec) a.set_option(net::socket_base::reuse_address(true), ec);
  if (!ec) a.bind(endpoint, ec);
  if (!ec) a.listen(net::socket_base::max_listen_connections, ec);
  if (ec)
    throw InputError(address + ":" + std::to_string(port), 0,
                     "cannot listen: " + ec.message() +
                         " (the port is in use, or the address is not this machine's)");
}

HttpServer::~HttpServer() {
  Stop();
  impl_->slow_pool.join();
}

int HttpServer::port() const {
  beast::error_code ec;
  return impl_->acceptor.local_endpoint(ec).port();
}

void HttpServer::Run() {
  impl_->Accept();
  std::vector<std::thread> threads;
  for (int i = 1; i < impl_->io_threads; ++i) threads.emplace_back([this] { impl_->ioc.run(); });
  impl_->ioc.run();
  for (auto& t : threads) t.join();
  impl_->slow_pool.join();
}

void HttpServer::Stop() {
  impl_->ioc.stop();
}

int HttpServer::open_connections() const {
  std::lock_guard<std::mutex> lock(impl_->peers_mutex);
  return impl_->connections;
}

}  // namespace facestudy::web
