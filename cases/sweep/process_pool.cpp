#include "cases/sweep/process_pool.hpp"

#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstring>
#include <fcntl.h>
#include <spawn.h>
#include <stdexcept>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>

extern char** environ;

namespace rw::sweep {

namespace {

using Clock = std::chrono::steady_clock;

volatile std::sig_atomic_t g_stop_signal = 0;

extern "C" void on_stop_signal(int sig) { g_stop_signal = sig; }

// SIGINT and SIGTERM handlers for the pool's lifetime, the previous ones restored after.
class StopSignals {
 public:
  StopSignals() {
    g_stop_signal = 0;
    struct sigaction sa {};
    sa.sa_handler = on_stop_signal;
    sigemptyset(&sa.sa_mask);
    sigaction(SIGINT, &sa, &old_int_);
    sigaction(SIGTERM, &sa, &old_term_);
  }
  ~StopSignals() {
    sigaction(SIGINT, &old_int_, nullptr);
    sigaction(SIGTERM, &old_term_, nullptr);
  }
  StopSignals(const StopSignals&) = delete;
  StopSignals& operator=(const StopSignals&) = delete;

 private:
  struct sigaction old_int_ {}, old_term_ {};
};

double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

// Starts one job; returns its pid, or -1 with `error` set.
pid_t spawn(const ProcessJob& job, std::string& error) {
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  const std::string log = job.log_file.empty() ? std::string("/dev/null") : std::filesystem::absolute(job.log_file).string();
  posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&actions, STDOUT_FILENO, STDERR_FILENO);
  const std::string cwd = job.cwd.string();
  if (!cwd.empty()) posix_spawn_file_actions_addchdir_np(&actions, cwd.c_str());
  std::vector<char*> argv;
  for (const std::string& a : job.argv) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  pid_t pid = -1;
  const int rc = job.argv.empty() ? EINVAL : posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (rc != 0) {
    error = (job.argv.empty() ? std::string("empty command") : job.argv[0]) + ": " + std::strerror(rc);
    return -1;
  }
  return pid;
}

}  // namespace

std::string ProcessOutcome::describe() const {
  if (cancelled) return "not started (interrupted)";
  if (!started) return "could not start: " + start_error;
  if (signal) return "killed by signal " + std::to_string(signal) + " (" + strsignal(signal) + ")";
  return "exit code " + std::to_string(exit_code);
}

std::vector<ProcessOutcome> run_process_pool(const std::vector<ProcessJob>& jobs, int parallel,
                                             const PoolObserver& observer, bool* interrupted) {
  if (parallel < 1) throw std::invalid_argument("run_process_pool: parallel = " + std::to_string(parallel) + " (expected >= 1)");
  std::vector<ProcessOutcome> out(jobs.size());
  struct Running {
    std::size_t job;
    pid_t pid;
    Clock::time_point start;
  };
  std::vector<Running> running;
  PoolStatus status;
  status.total = jobs.size();
  const Clock::time_point t0 = Clock::now();
  Clock::time_point last_report = t0;
  std::size_t next = 0;
  const StopSignals stop_signals;
  bool stopping = false;
  const auto report = [&] {
    if (!observer) return;
    status.running.clear();
    status.running_s.clear();
    for (const Running& r : running) {
      status.running.push_back(r.job);
      status.running_s.push_back(seconds_since(r.start));
    }
    status.elapsed_s = seconds_since(t0);
    observer(status);
    last_report = Clock::now();
  };
  while (next < jobs.size() || !running.empty()) {
    bool changed = false;
    if (g_stop_signal && !stopping) {
      stopping = true;
      for (const Running& r : running) kill(r.pid, SIGTERM);
      for (; next < jobs.size(); ++next) out[next].cancelled = true;
    }
    while (next < jobs.size() && static_cast<int>(running.size()) < parallel) {
      const std::size_t j = next++;
      std::string error;
      const pid_t pid = spawn(jobs[j], error);
      changed = true;
      if (pid < 0) {
        out[j].start_error = error;
        ++status.done;
        ++status.failed;
        status.finished_s.push_back(0.0);
        continue;
      }
      out[j].started = true;
      running.push_back({j, pid, Clock::now()});
    }
    for (auto it = running.begin(); it != running.end();) {
      int ws = 0;
      const pid_t r = waitpid(it->pid, &ws, WNOHANG);
      if (r == 0 || (r < 0 && errno == EINTR)) {
        ++it;
        continue;
      }
      ProcessOutcome& o = out[it->job];
      o.wall_s = seconds_since(it->start);
      if (r < 0) {
        o.exit_code = -1;
        o.start_error = std::strerror(errno);
      } else if (WIFSIGNALED(ws)) {
        o.signal = WTERMSIG(ws);
      } else {
        o.exit_code = WEXITSTATUS(ws);
      }
      ++status.done;
      if (!o.ok()) ++status.failed;
      status.finished_s.push_back(o.wall_s);
      it = running.erase(it);
      changed = true;
    }
    if (changed || seconds_since(last_report) >= 1.0) report();
    if (!running.empty()) std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  if (interrupted) *interrupted = stopping;
  return out;
}

}  // namespace rw::sweep
