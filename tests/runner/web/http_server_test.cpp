// The HTTP transport of `facestudy serve` over real sockets on a free port: byte ranges,
// the limits on headers and bodies (each refused before it is buffered), the header
// deadline against slow clients, connection caps, the slow pool's bound, keep-alive.
#include "runner/web/http_server.h"

#include <arpa/inet.h>
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <string>
#include <thread>

namespace facestudy::web {
namespace {

using namespace std::chrono_literals;

TEST(ParseOneRange, ReadsTheThreeFormsAndRefusesTheRest) {
  const auto r = [](const char* h) { return ParseOneRange(h, 1000); };
  EXPECT_TRUE(r("bytes=0-99").ok);
  EXPECT_EQ(r("bytes=0-99").last, 99u);
  EXPECT_EQ(r("bytes=900-").first, 900u);
  EXPECT_EQ(r("bytes=900-").last, 999u);
  EXPECT_EQ(r("bytes=-10").first, 990u);
  EXPECT_EQ(r("bytes=-5000").first, 0u);      // a suffix longer than the body: all of it
  EXPECT_EQ(r("bytes=10-99999").last, 999u);  // clipped to the body
  for (const char* bad : {"bytes=0-1,5-6", "bytes=1000-", "bytes=5-4", "bytes=-0", "items=0-1",
                          "bytes=a-b", "bytes=", "bytes=-", "bytes=99999999999999999999-"})
    EXPECT_FALSE(r(bad).ok) << bad;
}

// A client on a raw socket: sends `data`, reads until the server closes or `wait` passes.
struct Raw {
  explicit Raw(int port) {
    fd = ::socket(AF_INET, SOCK_STREAM, 0);
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_port = htons(static_cast<uint16_t>(port));
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    connected = ::connect(fd, reinterpret_cast<sockaddr*>(&a), sizeof a) == 0;
  }
  ~Raw() { ::close(fd); }
  void Send(const std::string& data) const {
    for (size_t sent = 0; sent < data.size();) {
      const ssize_t n = ::send(fd, data.data() + sent, data.size() - sent, MSG_NOSIGNAL);
      if (n <= 0) return;
      sent += static_cast<size_t>(n);
    }
  }
  // Everything until the server closes (true) or `wait` passes (false).
  bool ReadAll(std::string* out, std::chrono::milliseconds wait) const {
    const auto end = std::chrono::steady_clock::now() + wait;
    char buf[65536];
    while (std::chrono::steady_clock::now() < end) {
      pollfd p{fd, POLLIN, 0};
      if (::poll(&p, 1, 50) <= 0) continue;
      const ssize_t n = ::recv(fd, buf, sizeof buf, 0);
      if (n <= 0) return true;
      out->append(buf, static_cast<size_t>(n));
    }
    return false;
  }
  int fd = -1;
  bool connected = false;
};

int Status(const std::string& reply) {
  return reply.rfind("HTTP/1.", 0) == 0 && reply.size() > 12 ? std::stoi(reply.substr(9, 3)) : 0;
}

class HttpServerTest : public ::testing::Test {
 protected:
  void Start(HttpLimits limits) {
    body_ = std::string(1000, 'm');
    for (size_t i = 0; i < body_.size(); ++i) body_[i] = static_cast<char>('a' + i % 26);
    HttpHandlers h;
    h.handle = [this](const HttpRequest& req) {
      if (req.path == "/slow") {
        while (!release_) std::this_thread::sleep_for(1ms);
        return HttpReply::Text(200, "slow");
      }
      HttpReply r;
      r.body = body_;
      r.ranges = req.path == "/movie";
      if (req.method == "POST") r = HttpReply::Text(200, "got " + std::to_string(req.body.size()));
      return r;
    };
    h.is_slow = [](const HttpRequest& req) { return req.path == "/slow" || req.method == "POST"; };
    server_ = std::make_unique<HttpServer>("127.0.0.1", 0, limits, h, 2, 1);
    thread_ = std::thread([this] { server_->Run(); });
  }
  void TearDown() override {
    release_ = true;
    if (server_) server_->Stop();
    if (thread_.joinable()) thread_.join();
  }
  std::string Ask(const std::string& request, std::chrono::milliseconds wait = 3000ms) {
    Raw c(server_->port());
    EXPECT_TRUE(c.connected);
    c.Send(request);
    std::string reply;
    c.ReadAll(&reply, wait);
    return reply;
  }
  std::string body_;
  std::atomic<bool> release_{false};
  std::unique_ptr<HttpServer> server_;
  std::thread thread_;
};

TEST_F(HttpServerTest, ServesOneRangeAndRefusesMultipleRanges) {
  Start({});
  const char* get = "GET /movie HTTP/1.1\r\nHost: x\r\nConnection: close\r\n";
  std::string whole = Ask(std::string(get) + "\r\n");
  EXPECT_EQ(Status(whole), 200);
  EXPECT_NE(whole.find("Accept-Ranges: bytes"), std::string::npos);
  EXPECT_EQ(whole.substr(whole.size() - 1000), body_);
  const std::string part = Ask(std::string(get) + "Range: bytes=26-51\r\n\r\n");
  EXPECT_EQ(Status(part), 206);
  EXPECT_NE(part.find("Content-Range: bytes 26-51/1000"), std::string::npos);
  EXPECT_EQ(part.substr(part.size() - 26), "abcdefghijklmnopqrstuvwxyz");
  // 1,000 ranges in one header: refused, not a reply of 1,000 parts.
  std::string many = "Range: bytes=0-999";
  for (int i = 1; i < 1000; ++i) many += ",0-999";
  const std::string multi = Ask(std::string(get) + many.substr(0, 7000) + "\r\n\r\n");
  EXPECT_EQ(Status(multi), 416);
  EXPECT_LT(multi.size(), 2000u);
  EXPECT_NE(multi.find("Content-Range: bytes */1000"), std::string::npos);
  EXPECT_EQ(Status(Ask(std::string(get) + "Range: bytes=5000-\r\n\r\n")), 416);
}

TEST_F(HttpServerTest, RefusesBodiesItCannotBoundBeforeReadingThem) {
  HttpLimits l;
  l.max_body_bytes = 100;
  Start(l);
  const std::string post = "POST /api HTTP/1.1\r\nHost: x\r\n";
  EXPECT_EQ(Status(Ask(post + "Connection: close\r\nContent-Length: 5\r\n\r\nhello")), 200);
  // Chunked, without a length, over the limit: refused after the headers alone (the
  // client goes on sending; the reply still reaches it).
  EXPECT_EQ(Status(Ask(post + "Transfer-Encoding: chunked\r\n\r\n" + std::string(300000, 'x'))),
            411);
  EXPECT_EQ(Status(Ask(post + "\r\n{}")), 411);
  EXPECT_EQ(Status(Ask(post + "Content-Length: 300000000\r\n\r\n" + std::string(300000, 'x'))),
            413);
  EXPECT_EQ(Status(Ask(post + "Content-Length: -5\r\n\r\n")), 400);
  EXPECT_EQ(Status(Ask("GET /movie HTTP/1.1\r\nContent-Length: 3\r\n\r\nabc")), 400);
}

TEST_F(HttpServerTest, RefusesTooManyOrTooLargeHeaders) {
  Start({});
  std::string many = "GET / HTTP/1.1\r\n";
  for (int i = 0; i < 65; ++i) many += "X-A: 1\r\n";
  EXPECT_EQ(Status(Ask(many + "\r\n")), 431);
  std::string flood = "GET / HTTP/1.1\r\n";
  for (int i = 0; i < 10000; ++i) flood += "X-B: 1\r\n";
  EXPECT_EQ(Status(Ask(flood + "\r\n")), 431);
  EXPECT_EQ(Status(Ask("GET / HTTP/1.1\r\nX-C: " + std::string(100000, 'c') + "\r\n\r\n")), 431);
  EXPECT_EQ(Status(Ask("GARBAGE\r\n\r\n")), 400);
}

TEST_F(HttpServerTest, ClosesAConnectionWhoseHeadersDoNotArriveInTime) {
  HttpLimits l;
  l.header_deadline = 300ms;
  Start(l);
  Raw slow(server_->port());
  ASSERT_TRUE(slow.connected);
  slow.Send("GET / HTTP/1.1\r\nHost: x\r\n");
  // A byte every 100 ms keeps each read short, but not the headers as a whole.
  std::string reply;
  bool closed = false;
  for (int i = 0; i < 30 && !closed; ++i) {
    slow.Send("X");
    closed = slow.ReadAll(&reply, 100ms);
  }
  EXPECT_TRUE(closed) << "a slow client held the connection for 3 s";
  EXPECT_EQ(Status(Ask("GET / HTTP/1.1\r\nConnection: close\r\n\r\n")), 200);
}

TEST_F(HttpServerTest, CapsConnectionsPerAddress) {
  HttpLimits l;
  l.max_connections_per_address = 4;
  Start(l);
  std::vector<std::unique_ptr<Raw>> held;
  for (int i = 0; i < 4; ++i) held.push_back(std::make_unique<Raw>(server_->port()));
  for (int i = 0; i < 50 && server_->open_connections() < 4; ++i) std::this_thread::sleep_for(10ms);
  EXPECT_EQ(server_->open_connections(), 4);
  std::string reply;
  Raw fifth(server_->port());
  fifth.Send("GET / HTTP/1.1\r\n\r\n");
  EXPECT_TRUE(fifth.ReadAll(&reply, 2000ms));  // closed at accept
  EXPECT_EQ(reply, "");
  held.clear();
  for (int i = 0; i < 200 && server_->open_connections() > 0; ++i)
    std::this_thread::sleep_for(10ms);
  EXPECT_EQ(Status(Ask("GET / HTTP/1.1\r\nConnection: close\r\n\r\n")), 200);
}

TEST_F(HttpServerTest, ABlockedSlowHandlerLeavesTheRestServedAndItsQueueBounded) {
  HttpLimits l;
  l.max_pending_slow = 3;
  Start(l);
  std::vector<std::unique_ptr<Raw>> waiting;
  for (int i = 0; i < 3; ++i) {
    waiting.push_back(std::make_unique<Raw>(server_->port()));
    waiting.back()->Send("GET /slow HTTP/1.1\r\n\r\n");
  }
  std::this_thread::sleep_for(200ms);
  EXPECT_EQ(Status(Ask("GET /slow HTTP/1.1\r\nConnection: close\r\n\r\n")),
            503);  // the queue is full
  EXPECT_EQ(Status(Ask("GET /movie HTTP/1.1\r\nConnection: close\r\n\r\n")), 200);
  release_ = true;
  for (auto& w : waiting) {
    std::string reply;
    w->ReadAll(&reply, 500ms);
    EXPECT_EQ(Status(reply), 200);
  }
}

TEST_F(HttpServerTest, KeepsAConnectionAliveAcrossRequests) {
  Start({});
  Raw c(server_->port());
  std::string reply;
  c.Send("GET /movie HTTP/1.1\r\n\r\nPOST /x HTTP/1.1\r\nContent-Length: 3\r\n\r\nabc");
  c.ReadAll(&reply, 500ms);
  EXPECT_EQ(Status(reply), 200);
  EXPECT_NE(reply.find("got 3"), std::string::npos);
}

}  // namespace
}  // namespace facestudy::web
