// `railweld run`: one case from the resolved config to a complete run folder
// (cases/pictures/run_layout.hpp): assemble, settle, roll from run.start_x_m to
// run.end_x_m (run.mode = "static": settle only), sample a history row every
// run.history_interval_m of wheel travel and a field output every
// run.field_interval_m (and at the end), then write history.csv, fields.pvd,
// summary.json and, when output.images, the pictures. Every file is written
// atomically; history.csv, fields.pvd and summary.json (status "interrupted") are
// also flushed at every field output, so the folder is always readable.
// Stability guards: a failed step (non-finite state, inverted element), a non-finite
// contact force or an energy residual above run.max_energy_error stop the run with
// summary status "failed", a one-line diagnosis (element, position, likely cause)
// and exit code 4; the files written so far stay valid.
// The whole mutable state is one RunState (run_state.hpp) owned by the driver;
// the phases (assemble, settle, start_rolling, roll_step) act only on it.
#pragma once

#include "cases/config/case_config.hpp"
#include "cases/run/run_state.hpp"

#include <filesystem>
#include <memory>

namespace rw {

inline constexpr int kRunExitOk = 0;
inline constexpr int kRunExitInvalid = 2;   // bad input or output folder refused; nothing written
inline constexpr int kRunExitUnstable = 4;  // a stability guard stopped the run

struct RunOptions {
  std::filesystem::path out_dir;
  int threads = 0;  // > 0: OpenMP threads
  bool quiet = false;
  bool force = false;  // overwrite another case's results
  bool resume = false;  // continue from the newest valid checkpoint in out_dir/checkpoints
};

int run_case(const CaseConfig& c, const RunOptions& o);

}  // namespace rw
