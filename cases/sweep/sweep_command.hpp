// `railweld sweep`: after the sweep file and every run were validated (by the
// caller), runs what is not complete yet (sweep_runner.hpp), then writes the
// results (sweep_report.hpp) and prints where they are and which runs failed.
// Exit code: 0 every run complete, 1 any run failed or a result file could
// not be written.
#pragma once

#include "cases/config/sweep.hpp"
#include "cases/sweep/sweep_runner.hpp"

#include <filesystem>
#include <optional>
#include <vector>

namespace rw::sweep {

struct SweepCommandArgs {
  std::filesystem::path out_dir;
  std::optional<int> jobs;             // default: one per core (at most one per run to do)
  std::optional<int> threads_per_run;  // default: cores / jobs, at least 1
  bool quiet = false;
};

int sweep_command(const SweepConfig& sweep, const std::vector<SweepRun>& runs, const SweepCommandArgs& args,
                  const RunCommand& command = {});

}  // namespace rw::sweep
