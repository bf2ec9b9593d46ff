#include "stimuli/stimulus_set/render_workers.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/mman.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <climits>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <new>
#include <stdexcept>
#include <string>
#include <thread>
#include <type_traits>
#include <vector>

#include "facestudy/common/input_error.h"

namespace facestudy::stimulus_set {

namespace fs = std::filesystem;

namespace {

// A job counter that forked workers share (anonymous shared memory).
struct SharedCounter {
  static_assert(std::atomic<int>::is_always_lock_free);
  std::atomic<int>* value = nullptr;
  SharedCounter() {
    void* p = mmap(nullptr, sizeof(std::atomic<int>), PROT_READ | PROT_WRITE,
                   MAP_SHARED | MAP_ANONYMOUS, -1, 0);
    if (p == MAP_FAILED) throw std::runtime_error("mmap: " + std::string(strerror(errno)));
    value = new (p) std::atomic<int>(0);
  }
  ~SharedCounter() { munmap(value, sizeof(std::atomic<int>)); }
  SharedCounter(const SharedCounter&) = delete;
  SharedCounter& operator=(const SharedCounter&) = delete;
};

// What a worker sends per movie, or once for its failure. Under PIPE_BUF bytes, so that
// the workers' writes to one pipe never interleave.
struct WorkerRecord {
  int32_t job = -1;  // >= 0: the movie rendered; -1: the worker failed (error_*)
  MovieResult result;
  float eye[3] = {}, target[3] = {}, fov_deg = 0, near_mm = 0, far_mm = 0;  // its camera
  int32_t error_kind = 0;  // 1: InputError, 2: any other exception
  int32_t error_line = 0;
  char error_file[512] = {}, error_problem[2048] = {}, error_place[256] = {};
};
static_assert(std::is_trivially_copyable_v<WorkerRecord> && sizeof(WorkerRecord) <= PIPE_BUF);

void PutCamera(const render::Camera& c, WorkerRecord* r) {
  for (int i = 0; i < 3; ++i) r->eye[i] = c.eye[i], r->target[i] = c.target[i];
  r->fov_deg = c.vertical_fov_deg, r->near_mm = c.near_mm, r->far_mm = c.far_mm;
}

render::Camera GetCamera(const WorkerRecord& r) {
  render::Camera c;
  for (int i = 0; i < 3; ++i) c.eye[i] = r.eye[i], c.target[i] = r.target[i];
  c.vertical_fov_deg = r.fov_deg, c.near_mm = r.near_mm, c.far_mm = r.far_mm;
  return c;
}

void PutError(int kind, const std::string& file, int line, const std::string& problem,
              const std::string& place, WorkerRecord* r) {
  r->job = -1, r->error_kind = kind, r->error_line = line;
  std::snprintf(r->error_file, sizeof r->error_file, "%s", file.c_str());
  std::snprintf(r->error_problem, sizeof r->error_problem, "%s", problem.c_str());
  std::snprintf(r->error_place, sizeof r->error_place, "%s", place.c_str());
}

void WriteRecord(int fd, const WorkerRecord& r) {
  const char* p = reinterpret_cast<const char*>(&r);
  for (size_t left = sizeof r; left > 0;) {
    const ssize_t n = write(fd, p, left);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) _exit(3);  // the parent is gone
    p += n, left -= static_cast<size_t>(n);
  }
}

// A worker process: its own renderer (LP_NUM_THREADS=0 with a core of its own, unless
// set), start(renderer), then movies taken from the shared counter until none is left
// or a worker failed. Never returns.
[[noreturn]] void WorkerMain(const render::RendererOptions& options,
                             const std::function<render::Camera(render::OffscreenRenderer&)>& start,
                             const std::function<MovieResult(render::OffscreenRenderer&, int)>& run,
                             SharedCounter& next, int n_jobs, int fd, bool own_core) {
  WorkerRecord r;
  int code = 0;
  try {
    if (own_core) setenv("LP_NUM_THREADS", "0", 0);
    render::OffscreenRenderer renderer(options);
    PutCamera(start(renderer), &r);
    for (int job; (job = next.value->fetch_add(1)) < n_jobs;) {
      r.job = job;
      r.result = run(renderer, job);
      WriteRecord(fd, r);
    }
  } catch (const InputError& e) {
    PutError(1, e.file(), e.line(), e.problem(), e.place(), &r), code = 1;
  } catch (const std::exception& e) {
    PutError(2, "", 0, e.what(), "", &r), code = 1;
  } catch (...) {
    PutError(2, "", 0, "unknown exception in a render worker", "", &r), code = 1;
  }
  if (code) {
    next.value->store(n_jobs);  // the others stop after their current movie
    WriteRecord(fd, r);
  }
  close(fd);
  _exit(code);
}

// The parent's end of the workers' pipe. Destroyed before Finish() (the parent failed),
// it stops the workers and reaps them.
class WorkerRecords {
 public:
  WorkerRecords(int fd, std::vector<pid_t> pids, SharedCounter& next, int n_jobs)
      : fd_(fd), pids_(std::move(pids)), next_(next), n_jobs_(n_jobs) {}
  ~WorkerRecords() {
    if (finished_) return;
    next_.value->store(n_jobs_);
    for (pid_t pid : pids_) kill(pid, SIGTERM);
    close(fd_);
    for (pid_t pid : pids_) waitpid(pid, nullptr, 0);
  }
  WorkerRecords(const WorkerRecords&) = delete;
  WorkerRecords& operator=(const WorkerRecords&) = delete;

  // The next movie's record; false once every worker has closed the pipe. A failure is
  // kept for Finish().
  bool Next(WorkerRecord* r) {
    for (;;) {
      char* p = reinterpret_cast<char*>(r);
      size_t got = 0;
      while (got < sizeof *r) {
        const ssize_t n = read(fd_, p + got, sizeof *r - got);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) return false;  // closed (a torn record only if a worker died mid-write)
        got += static_cast<size_t>(n);
      }
      if (r->job >= 0 && r->job < n_jobs_) return true;
      if (!failed_) failed_ = true, first_error_ = *r;
    }
  }

  // Reaps the workers; rethrows the first failure, or reports a worker that died.
  void Finish() {
    finished_ = true;
    close(fd_);
    std::string died;
    for (pid_t pid : pids_) {
      int status = 0;
      while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
      }
      if (WIFSIGNALED(status))
        died = "a render worker was killed by signal " + std::to_string(WTERMSIG(status));
      else if (WIFEXITED(status) && WEXITSTATUS(status) != 0 && died.empty())
        died = "a render worker exited with status " + std::to_string(WEXITSTATUS(status));
    }
    if (failed_ && first_error_.error_kind == 1)
      throw InputError(first_error_.error_file, first_error_.error_line, first_error_.error_problem,
                       first_error_.error_place);
    if (failed_) throw std::runtime_error(first_error_.error_problem);
    if (!died.empty()) throw std::runtime_error(died);
  }

 private:
  int fd_;
  std::vector<pid_t> pids_;
  SharedCounter& next_;
  int n_jobs_;
  bool finished_ = false, failed_ = false;
  WorkerRecord first_error_;
};

// fork() copies only the calling thread. A lock that another thread held, or the state of
// an EGL driver and its rasterizer threads, would be copied half-made into every worker:
// the workers must be forked from a process with one thread that never used EGL.
void CheckForkable() {
  if (render::OffscreenRenderer::UsedInThisProcess())
    throw std::logic_error(
        "RunRenderWorkers: EGL was used in this process before the workers are "
        "forked (movie_jobs.h)");
  int threads = 0;
  for ([[maybe_unused]] const auto& task : fs::directory_iterator("/proc/self/task")) ++threads;
  if (threads != 1)
    throw std::logic_error("RunRenderWorkers: " + std::to_string(threads) +
                           " threads in this process before the workers are forked (need 1)");
}

}  // namespace

render::Camera RunRenderWorkers(
    const render::RendererOptions& options, int n_jobs, int workers,
    const std::function<render::Camera(render::OffscreenRenderer&)>& start,
    const std::function<MovieResult(render::OffscreenRenderer&, int)>& job,
    const std::function<void(int, const MovieResult&)>& done) {
  workers = std::max(1, std::min(workers, n_jobs));
  CheckForkable();
  SharedCounter next_job;
  int fds[2];
  if (pipe2(fds, O_CLOEXEC) != 0) throw std::runtime_error("pipe: " + std::string(strerror(errno)));
  // Each worker has a core to itself when there are as many as cores: llvmpipe then
  // rasterizes on the drawing thread, sparing the hand-over to its own threads.
  const bool own_core = workers >= static_cast<int>(std::thread::hardware_concurrency());
  std::fflush(nullptr);  // nothing buffered is written twice
  std::vector<pid_t> pids;
  const pid_t parent = getpid();
  int fork_error = 0;
  for (int w = 0; w < workers; ++w) {
    const pid_t pid = fork();
    if (pid == 0) {
      // A worker dies with the parent (killed by a time limit, say), and writes nothing more.
      prctl(PR_SET_PDEATHSIG, SIGKILL);
      if (getppid() != parent) _exit(4);
      close(fds[0]);
      WorkerMain(options, start, job, next_job, n_jobs, fds[1], own_core);
    }
    if (pid < 0) {
      fork_error = errno;
      break;
    }
    pids.push_back(pid);
  }
  close(fds[1]);
  WorkerRecords records(fds[0], pids, next_job, n_jobs);
  if (pids.empty()) throw std::runtime_error("fork: " + std::string(strerror(fork_error)));
  render::Camera camera;
  for (WorkerRecord r; records.Next(&r);) {
    camera = GetCamera(r);
    done(r.job, r.result);
  }
  records.Finish();
  return camera;
}

}  // namespace facestudy::stimulus_set
