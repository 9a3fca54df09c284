#include "batch.hpp"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <optional>
#include <stdexcept>

#include <fmt/format.h>

#include "soccerbiped/model/data_error.hpp"

namespace soccerbiped::eval {
namespace {

bool parse_int(const std::string& text, int* out) {
  if (text.empty() || text.find_first_not_of("0123456789") != std::string::npos || text.size() > 9) return false;
  *out = std::atoi(text.c_str());
  return true;
}

// ---- worker protocol -------------------------------------------------------
// Parent -> worker: a job number (int32; -1 = quit). Worker -> parent: one
// frame per job, a kind byte, a length (uint32) and that many bytes:
//   'R' the record's JSON line; 'D' a DataError as source\0path\0reason;
//   'E' any other error's message.

bool write_all(int fd, const void* data, std::size_t size) {
  const char* p = static_cast<const char*>(data);
  while (size > 0) {
    const ssize_t n = ::write(fd, p, size);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    p += n;
    size -= static_cast<std::size_t>(n);
  }
  return true;
}

bool read_all(int fd, void* data, std::size_t size) {
  char* p = static_cast<char*>(data);
  while (size > 0) {
    const ssize_t n = ::read(fd, p, size);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    p += n;
    size -= static_cast<std::size_t>(n);
  }
  return true;
}

bool write_frame(int fd, char kind, const std::string& body) {
  const auto size = static_cast<std::uint32_t>(body.size());
  return write_all(fd, &kind, 1) && write_all(fd, &size, sizeof size) && write_all(fd, body.data(), body.size());
}

bool read_frame(int fd, char* kind, std::string* body) {
  std::uint32_t size = 0;
  if (!read_all(fd, kind, 1) || !read_all(fd, &size, sizeof size)) return false;
  body->resize(size);
  return read_all(fd, body->data(), size);
}

[[noreturn]] void worker_main(const BatchPlan& plan, const BackendRegistry& backends,
                              const std::vector<std::pair<std::string, int>>& jobs, int in, int out) {
  // A worker stopped by the parent just ends; handlers the parent installed
  // (a test framework's, say) would report a failure that is not one.
  ::signal(SIGTERM, SIG_DFL);
  ::signal(SIGINT, SIG_DFL);
  std::int32_t k = -1;
  while (read_all(in, &k, sizeof k) && k >= 0 && static_cast<std::size_t>(k) < jobs.size()) {
    bool sent = false;
    try {
      sent = write_frame(out, 'R', to_json_line(run_trial(plan, backends, jobs[k].first, jobs[k].second)));
    } catch (const DataError& e) {
      sent = write_frame(out, 'D', e.source() + '\0' + e.path() + '\0' + e.reason());
    } catch (const std::exception& e) {
      sent = write_frame(out, 'E', e.what());
    }
    if (!sent) break;
  }
  std::fflush(stderr);
  ::_exit(0);  // no atexit handlers or stdio buffers inherited from the parent
}

struct Worker {
  pid_t pid = -1;
  int to_worker = -1, from_worker = -1;
  std::optional<std::size_t> job;  // the one in flight
};

std::string exit_text(int status) {
  if (WIFSIGNALED(status)) return fmt::format("killed by signal {} ({})", WTERMSIG(status), strsignal(WTERMSIG(status)));
  return fmt::format("exit status {}", WEXITSTATUS(status));
}

// Frames a failed trial as the exception the caller sees.
[[noreturn]] void throw_trial_error(const std::string& what_trial, char kind, const std::string& body) {
  if (kind == 'D') {
    const std::size_t a = body.find('\0'), b = body.find('\0', a + 1);
    if (a != std::string::npos && b != std::string::npos)
      throw DataError(body.substr(0, a), body.substr(a + 1, b - a - 1), body.substr(b + 1));
  }
  throw std::runtime_error(what_trial + ": " + body);
}

class Pool {
 public:
  Pool(const BatchPlan& plan, const BackendRegistry& backends, const std::vector<std::pair<std::string, int>>& jobs,
       int count) {
    std::fflush(stdout);
    std::fflush(stderr);
    for (int i = 0; i < count; ++i) {
      int down[2], up[2];
      if (::pipe(down) != 0 || ::pipe(up) != 0) throw std::runtime_error("cannot create pipes for the workers");
      const pid_t pid = ::fork();
      if (pid < 0) throw std::runtime_error(fmt::format("cannot fork worker {}: {}", i, std::strerror(errno)));
      if (pid == 0) {
        ::close(down[1]);
        ::close(up[0]);
        for (const Worker& w : workers_) {  // the siblings' pipes are not ours
          ::close(w.to_worker);
          ::close(w.from_worker);
        }
        worker_main(plan, backends, jobs, down[0], up[1]);
      }
      ::close(down[0]);
      ::close(up[1]);
      ::fcntl(down[1], F_SETFD, FD_CLOEXEC);
      ::fcntl(up[0], F_SETFD, FD_CLOEXEC);
      workers_.push_back({pid, down[1], up[0], std::nullopt});
    }
  }
  Pool(const Pool&) = delete;
  Pool& operator=(const Pool&) = delete;

  ~Pool() { shut_down(false); }

  std::vector<Worker>& workers() { return workers_; }

  /// Ends the workers: asks them to quit, or kills them after a failure.
  void shut_down(bool kill) {
    for (Worker& w : workers_) {
      if (w.pid > 0 && kill) ::kill(w.pid, SIGTERM);
      if (w.to_worker >= 0) {
        const std::int32_t quit = -1;
        write_all(w.to_worker, &quit, sizeof quit);
        ::close(w.to_worker);
      }
      if (w.from_worker >= 0) ::close(w.from_worker);
      w.to_worker = w.from_worker = -1;
      if (w.pid > 0) {
        int status = 0;
        ::waitpid(w.pid, &status, 0);
      }
      w.pid = -1;
    }
  }

 private:
  std::vector<Worker> workers_;
};

}  // namespace

Shard parse_shard(const std::string& text) {
  const std::size_t slash = text.find('/');
  Shard s;
  if (slash == std::string::npos || !parse_int(text.substr(0, slash), &s.index) ||
      !parse_int(text.substr(slash + 1), &s.count))
    throw DataError("--shard", text, "expected i/n with whole numbers, e.g. 0/4");
  if (s.count < 1 || s.index >= s.count)
    throw DataError("--shard", text, fmt::format("need 0 <= i < n, got i = {}, n = {}", s.index, s.count));
  return s;
}

std::vector<std::pair<std::string, int>> batch_jobs(const BatchPlan& plan) {
  std::vector<std::pair<std::string, int>> jobs;
  for (const std::string& backend : plan.backends)
    for (int i = plan.shard.index; i < plan.trials; i += plan.shard.count) jobs.emplace_back(backend, i);
  return jobs;
}

TrialRecord run_trial(const BatchPlan& plan, const BackendRegistry& backends, const std::string& backend, int trial) {
  TrialRng rng = trial_rng(plan.base_seed, plan.family->name, static_cast<std::uint64_t>(trial));
  TrialInput in;
  in.backend = backend;
  in.index = trial;
  in.trials = plan.trials;
  in.seed = static_cast<std::uint32_t>(rng.next() >> 32);
  in.rng = &rng;
  in.backends = &backends;
  in.overrides = &plan.overrides;
  TrialResult result = plan.trial(in);

  TrialRecord r;
  r.family = plan.family->name;
  r.backend = backend;
  r.trial = trial;
  r.trials = plan.trials;
  r.base_seed = plan.base_seed;
  r.seed = in.seed;
  r.params = std::move(result.params);
  r.metrics = std::move(result.metrics);
  r.success = result.success;
  r.fell = result.fell;
  r.sim_time = result.sim_time;
  r.wall_time = result.wall_time;
  r.report = nlohmann::json::parse(result.report_json);
  r.details = std::move(result.details);
  r.replay = std::move(result.replay);
  r.non_finite = std::move(result.non_finite);
  for (const auto& [key, value] : r.metrics)
    if (value && !std::isfinite(*value)) r.non_finite.push_back("/metrics/" + key);
  return r;
}

std::vector<TrialRecord> run_batch(const BatchPlan& plan, const BackendRegistry& backends,
                                   const std::function<void(const TrialRecord&)>& on_record,
                                   const std::function<void(int, int)>& on_progress) {
  const std::vector<std::pair<std::string, int>> jobs = batch_jobs(plan);
  const int total = static_cast<int>(jobs.size());
  std::vector<std::optional<TrialRecord>> slots(jobs.size());
  std::size_t emitted = 0;
  int done = 0;
  const auto finished = [&](std::size_t k, TrialRecord record) {
    slots[k] = std::move(record);
    ++done;
    if (on_progress) on_progress(done, total);
    for (; emitted < slots.size() && slots[emitted]; ++emitted)
      if (on_record) on_record(*slots[emitted]);
  };
  const auto name = [&](std::size_t k) {
    return fmt::format("{} trial {} on {}", plan.family->name, jobs[k].second, jobs[k].first);
  };

  const int count = std::max(1, std::min(plan.jobs, total));
  if (count == 1) {
    for (std::size_t k = 0; k < jobs.size(); ++k) {
      try {
        finished(k, run_trial(plan, backends, jobs[k].first, jobs[k].second));
      } catch (const DataError&) {
        throw;
      } catch (const std::exception& e) {
        throw std::runtime_error(name(k) + ": " + e.what());
      }
    }
  } else {
    // A worker whose parent is gone gets EPIPE instead of dying silently.
    ::signal(SIGPIPE, SIG_IGN);
    Pool pool(plan, backends, jobs, count);
    std::size_t next = 0;
    const auto assign = [&](Worker& w) {
      if (next >= jobs.size()) return;
      const auto k = static_cast<std::int32_t>(next);
      if (!write_all(w.to_worker, &k, sizeof k)) throw std::runtime_error(name(next) + ": worker is gone");
      w.job = next++;
    };
    for (Worker& w : pool.workers()) assign(w);
    try {
      while (done < total) {
        std::vector<pollfd> fds;
        for (const Worker& w : pool.workers()) fds.push_back({w.from_worker, POLLIN, 0});
        if (::poll(fds.data(), fds.size(), -1) < 0) {
          if (errno == EINTR) continue;
          throw std::runtime_error(fmt::format("poll: {}", std::strerror(errno)));
        }
        for (std::size_t i = 0; i < fds.size(); ++i) {
          Worker& w = pool.workers()[i];
          if (!(fds[i].revents & (POLLIN | POLLHUP | POLLERR))) continue;
          if (!w.job) {  // an idle worker that went away: stop polling it
            ::close(w.from_worker);
            w.from_worker = -1;  // poll() skips negative descriptors
            continue;
          }
          const std::size_t k = *w.job;
          char kind = 0;
          std::string body;
          if (!read_frame(w.from_worker, &kind, &body)) {
            int status = 0;
            ::waitpid(w.pid, &status, 0);
            w.pid = -1;
            throw std::runtime_error(fmt::format("{}: its worker died ({})", name(k), exit_text(status)));
          }
          w.job.reset();
          if (kind != 'R') throw_trial_error(name(k), kind, body);
          finished(k, record_from_json_line(body, name(k)));
          assign(w);
        }
      }
    } catch (...) {
      pool.shut_down(true);
      throw;
    }
  }

  std::vector<TrialRecord> out;
  out.reserve(slots.size());
  for (std::optional<TrialRecord>& s : slots) out.push_back(std::move(*s));
  return out;
}

}  // namespace soccerbiped::eval
