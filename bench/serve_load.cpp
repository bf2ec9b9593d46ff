// A load generator for `facestudy serve`: N participants at once, each a thread with its
// own keep-alive connection, joining, starting a session and posting every trial of its
// plan in order (with a retry of one trial in ten, which must come back as a duplicate).
// Joins refused for now (429, 503) wait for Retry-After and try again, as the page does.
// Prints the latency of the trial POSTs (median, p90, p99, max, ms), the server's CPU time
// per trial (from /proc/<pid>/stat, when its pid is given) and then checks the study's
// database: every acknowledged trial stored once, nothing lost, nothing twice.
//
// usage: serve_load PORT STUDY_DIR [--participants 200] [--think-ms 0] [--server-pid PID]
#include <httplib.h>
#include <sqlite3.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <mutex>
#include <nlohmann/json.hpp>
#include <random>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

namespace {

using nlohmann::json;
using Clock = std::chrono::steady_clock;

double CpuSeconds(int pid) {  // utime + stime of a process, s
  std::ifstream in("/proc/" + std::to_string(pid) + "/stat");
  std::string s((std::istreambuf_iterator<char>(in)), {});
  const size_t close = s.rfind(')');
  if (close == std::string::npos) return 0;
  std::istringstream rest(s.substr(close + 2));
  std::string field;
  double ut = 0, st = 0;
  for (int i = 3; i <= 15 && rest >> field; ++i) {
    if (i == 14) ut = std::stod(field);
    if (i == 15) st = std::stod(field);
  }
  return (ut + st) / static_cast<double>(sysconf(_SC_CLK_TCK));
}

struct Totals {
  std::mutex mutex;
  std::vector<double> latency_ms;
  std::vector<std::string> participants;  // the pseudonyms the server gave ours
  std::atomic<int> acked{0}, duplicates_ok{0}, errors{0};
};

void Participant(int port, int index, int think_ms, Totals& totals) {
  httplib::Client c("127.0.0.1", port);
  c.set_keep_alive(true);
  c.set_tcp_nodelay(true);  // as browsers: no Nagle delay between headers and body
  c.set_read_timeout(30);
  std::mt19937 rng(static_cast<unsigned>(index));
  auto post = [&](const std::string& path, const json& body, const std::string& token) {
    httplib::Headers h;
    if (!token.empty()) h.emplace("Authorization", "Bearer " + token);
    return c.Post(path.c_str(), h, body.dump(), "application/json");
  };
  // Refused for now (a rate limit, a busy store): waits as long as Retry-After says and
  // tries again, as the page does.
  auto join = post("/api/join", {{"participant", "load" + std::to_string(index)}}, "");
  for (int tries = 0; tries < 120 && join && (join->status == 429 || join->status == 503);
       ++tries) {
    const int wait_s = std::max(1, std::atoi(join->get_header_value("Retry-After").c_str()));
    std::this_thread::sleep_for(
        std::chrono::milliseconds(std::uniform_int_distribution<int>(500, 1000 * wait_s)(rng)));
    join = post("/api/join", {{"participant", "load" + std::to_string(index)}}, "");
  }
  if (!join || join->status != 200) {
    std::fprintf(
        stderr, "join %d: %s\n", index,
        join ? std::to_string(join->status).c_str() : httplib::to_string(join.error()).c_str());
    return void(++totals.errors);
  }
  const json j = json::parse(join->body);
  const std::string token = j["token"];
  {
    std::lock_guard<std::mutex> lock(totals.mutex);
    totals.participants.push_back(j["participant"]);
  }
  auto ses = post("/api/session", {{"refresh_hz", 60.0}, {"client", {{"userAgent", "serve_load"}}}},
                  token);
  if (!ses || ses->status != 200) return void(++totals.errors);
  const long long session = json::parse(ses->body)["session"];
  json plan = j["plan"];
  size_t next = j["next"];
  std::vector<double> mine;
  while (next <= plan.size()) {
    if (think_ms > 0)
      std::this_thread::sleep_for(std::chrono::milliseconds(
          std::uniform_int_distribution<int>(think_ms / 2, think_ms * 3 / 2)(rng)));
    const json& t = plan[next - 1];
    const json body = {{"session", session},
                       {"trial", t["trial"]},
                       {"expression", t["expression"]},
                       {"a_left", t["a_left"]},
                       {"response", rng() % 2 ? "left" : "right"},
                       {"rt_s", 1.2},
                       {"refreshes_shown", 80},
                       {"refreshes_dropped", 0},
                       {"interval_ms_max", 17.1},
                       {"work_ms_median", 0.4},
                       {"focus_lost", 0}};
    const auto t0 = Clock::now();
    auto r = post("/api/trial", body, token);
    mine.push_back(std::chrono::duration<double, std::milli>(Clock::now() - t0).count());
    if (!r || r->status != 200) {
      if (++totals.errors < 5)
        std::fprintf(stderr, "trial: %s\n",
                     r ? (std::to_string(r->status) + " " + r->body).c_str()
                       : httplib::to_string(r.error()).c_str());
      continue;  // retried, as the page does
    }
    ++totals.acked;
    if (rng() % 10 == 0) {  // a retry of an acknowledged trial: must be a duplicate
      auto again = post("/api/trial", body, token);
      if (again && again->status == 200 && json::parse(again->body)["duplicate"] == true)
        ++totals.duplicates_ok;
      else
        ++totals.errors;
    }
    const json reply = json::parse(r->body);
    plan = reply["plan"];
    next = reply["next"];
  }
  std::lock_guard<std::mutex> lock(totals.mutex);
  totals.latency_ms.insert(totals.latency_ms.end(), mine.begin(), mine.end());
}

long long Count(sqlite3* db, const char* sql) {
  sqlite3_stmt* st = nullptr;
  sqlite3_prepare_v2(db, sql, -1, &st, nullptr);
  long long n = sqlite3_step(st) == SQLITE_ROW ? sqlite3_column_int64(st, 0) : -1;
  sqlite3_finalize(st);
  return n;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(
        stderr,
        "usage: serve_load PORT STUDY_DIR [--participants N] [--think-ms MS] [--server-pid PID]\n");
    return 2;
  }
  const int port = std::atoi(argv[1]);
  const std::string study = argv[2];
  int participants = 200, think_ms = 0, pid = 0;
  for (int i = 3; i + 1 < argc; i += 2) {
    const std::string k = argv[i];
    if (k == "--participants") participants = std::atoi(argv[i + 1]);
    if (k == "--think-ms") think_ms = std::atoi(argv[i + 1]);
    if (k == "--server-pid") pid = std::atoi(argv[i + 1]);
  }
  Totals totals;
  const double cpu0 = pid ? CpuSeconds(pid) : 0;
  const auto t0 = Clock::now();
  std::vector<std::thread> threads;
  for (int i = 0; i < participants; ++i)
    threads.emplace_back(Participant, port, i + 1, think_ms, std::ref(totals));
  for (auto& t : threads) t.join();
  const double wall = std::chrono::duration<double>(Clock::now() - t0).count();
  const double cpu = pid ? CpuSeconds(pid) - cpu0 : 0;
  std::vector<double>& l = totals.latency_ms;
  std::sort(l.begin(), l.end());
  auto q = [&](double p) {
    return l.empty() ? 0.0 : l[std::min(l.size() - 1, static_cast<size_t>(p * l.size()))];
  };
  std::printf(
      "participants %d, think time %d ms: %d trials acknowledged in %.1f s (%.0f trials/s), %d "
      "retries "
      "answered as duplicates, %d errors\n",
      participants, think_ms, totals.acked.load(), wall, totals.acked / wall,
      totals.duplicates_ok.load(), totals.errors.load());
  std::printf("trial POST latency, ms: median %.2f, p90 %.2f, p99 %.2f, max %.2f\n", q(0.5), q(0.9),
              q(0.99), l.empty() ? 0.0 : l.back());
  if (pid)
    std::printf("server CPU: %.3f ms per trial (all requests included, any attack too)\n",
                1e3 * cpu / std::max(1, totals.acked.load()));
  sqlite3* db = nullptr;
  sqlite3_open_v2((study + "/study.sqlite").c_str(), &db, SQLITE_OPEN_READONLY, nullptr);
  // Only our participants: other clients (serve_attack.py's join floods) may share the study.
  long long stored = 0, planned = 0, distinct = 0;
  for (const std::string& id : totals.participants) {
    const std::string who = " WHERE participant = '" + id + "'";  // letters and digits
    stored += Count(db, ("SELECT COUNT(*) FROM responses" + who).c_str());
    planned += Count(db, ("SELECT COUNT(*) FROM planned_trials" + who).c_str());
    distinct += Count(db, ("SELECT COUNT(DISTINCT trial) FROM responses" + who).c_str());
  }
  sqlite3_close(db);
  const bool ok =
      stored == totals.acked && distinct == stored && planned == stored && totals.errors == 0;
  std::printf("store: %lld responses of %lld planned, %lld distinct: %s\n", stored, planned,
              distinct, ok ? "none lost, none twice" : "MISMATCH");
  return ok ? 0 : 1;
}
