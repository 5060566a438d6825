// A pool of child processes: each job is a command (argv[0] is the program's
// path, not searched in PATH) started with posix_spawn in its own working
// folder, stdin from /dev/null, stdout and stderr into its log file; at most
// `parallel` run at a time, started in job order. A job that cannot start or
// exits non-zero or by a signal is reported in its outcome; the others go on.
// The observer is called after every start and every end and about once a
// second in between (progress display). Single-threaded; reaps only its own
// children (waitpid by pid). While it runs, SIGINT and SIGTERM are caught:
// the running children get SIGTERM, no new job starts, the pool waits for
// the children and returns (the previous handlers are restored, and
// `interrupted` tells the caller).
#pragma once

#include <cstddef>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace rw::sweep {

struct ProcessJob {
  std::vector<std::string> argv;   // argv[0]: path of the program
  std::filesystem::path cwd;       // "" = the current folder
  std::filesystem::path log_file;  // stdout + stderr (created, truncated)
};

struct ProcessOutcome {
  bool started = false;
  bool cancelled = false;    // not started because a signal stopped the pool
  std::string start_error;   // why it could not start
  int exit_code = -1;        // when it exited
  int signal = 0;            // when a signal ended it
  double wall_s = 0;

  bool ok() const { return started && signal == 0 && exit_code == 0; }
  // "exit code 1", "killed by signal 9 (Killed)", "could not start: ...", "not started (interrupted)"
  std::string describe() const;
};

struct PoolStatus {
  std::size_t total = 0, done = 0, failed = 0;  // done counts the failed ones too
  std::vector<std::size_t> running;             // job indices
  std::vector<double> running_s;                // seconds since each started
  std::vector<double> finished_s;               // wall time of each finished job
  double elapsed_s = 0;
};

using PoolObserver = std::function<void(const PoolStatus&)>;

// Outcomes in job order. parallel >= 1. `interrupted` (optional) is set when
// SIGINT or SIGTERM stopped the pool.
std::vector<ProcessOutcome> run_process_pool(const std::vector<ProcessJob>& jobs, int parallel,
                                             const PoolObserver& observer = {}, bool* interrupted = nullptr);

}  // namespace rw::sweep
