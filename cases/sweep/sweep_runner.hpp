// Running a sweep's runs: each run's folder DIR/<run id>, the check that a
// folder already holds the complete result of exactly this case (summary.json
// "complete" with the expanded case's hash: then it is skipped), and the
// launch of the others as child processes, `jobs` at a time, with a progress
// line (done/total, running runs with their wheel position, ETA). A run to
// (re)do gets its folder emptied first; its output goes to DIR/logs/<id>.log.
// RunCommand names the program: railweld itself (/proc/self/exe run ...) in
// `railweld sweep`, a stand-in in tests. Inputs borrowed; results owned.
#pragma once

#include "cases/config/case_config.hpp"
#include "cases/config/sweep.hpp"

#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

namespace rw::sweep {

struct PlannedRun {
  SweepRun run;
  std::filesystem::path dir;  // DIR/<run id>
  CaseConfig config;          // the expanded case
  std::string case_hash;      // rw::case_hash(config)
  double speed_kmh = 0;
  double weld_depth_mm = 0;   // pictures::case_weld_depth_mm(config)
};

// Loads each run's case (base case + overrides). Throws std::runtime_error
// with the loader's first error for a run that does not load (check_sweep_runs
// reports them all beforehand).
std::vector<PlannedRun> plan_runs(const SweepConfig& sweep, const std::vector<SweepRun>& runs,
                                  const std::filesystem::path& out_dir);

// "" when run.dir holds a complete result of this case, else why it must be
// (re)done ("no summary.json", "status interrupted", "case hash X, expected Y").
std::string redo_reason(const PlannedRun& run);

struct RunCommand {
  std::string program = "/proc/self/exe";
  std::vector<std::string> leading_args = {"run"};
};

// The child's argv: program, leading args, then
// BASE_CASE --out RUN_DIR --threads N --quiet [--set KEY=VALUE ...] (absolute
// paths; the child runs in the sweep file's folder, where the overrides' paths start).
std::vector<std::string> run_argv(const SweepConfig& sweep, const PlannedRun& run, int threads,
                                  const RunCommand& command);

struct ExecuteSettings {
  int jobs = 1;              // runs at a time
  int threads_per_run = 1;
  bool quiet = false;        // no progress line
  RunCommand command;
  std::FILE* progress = stderr;
};

struct ExecuteReport {
  std::vector<std::size_t> skipped;    // complete already
  std::vector<std::size_t> launched;
  std::vector<std::string> failures;   // one line per failed or cancelled run
  bool interrupted = false;            // SIGINT/SIGTERM stopped the runs (process_pool.hpp)
};

ExecuteReport execute_runs(const SweepConfig& sweep, const std::vector<PlannedRun>& runs,
                           const std::filesystem::path& out_dir, const ExecuteSettings& settings);

// The last wheel position in dir/history.csv, or NaN when there is none yet.
double last_history_position(const std::filesystem::path& run_dir);

}  // namespace rw::sweep
