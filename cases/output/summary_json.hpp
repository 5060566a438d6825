// summary.json of a run folder, per /work/brief/SUMMARY.md ("railweld-summary-1"):
// the contract's keys, plus the extras (residual_von_mises_rail_MPa,
// plastic_strain_max {weld, rail, wheel}, energy {balance_error, hourglass_ratio},
// run {element_updates_per_s, wall_s}) and the resolved case under "case".
// Figures that do not exist are null. Pure formatting of its inputs.
#pragma once

#include "cases/run/probes/force_peaks.hpp"
#include "cases/run/probes/stress_figures.hpp"
#include "cases/run/run_state.hpp"

#include <string>

namespace rw::output {

struct RunStatus {
  std::string status = "complete";  // "complete" | "interrupted" | "failed"
  std::string failure;              // one line, "" when none
  double wall_time_s = 0.0;
  int threads = 1;
};

std::string summary_json(const RunState& s, const ForceFigures& force, const StressFigures& stress, const RunStatus& st);

}  // namespace rw::output
