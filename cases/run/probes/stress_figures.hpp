// Stress and strain figures of a run (cases/README.md "Definitions"):
//  - von Mises before / during / after: the largest history-row maximum whose wheel
//    x is in the window, with the element's body, centroid x, y and depth below the
//    running surface (reference configuration);
//  - residual: at the current state (call it after the pass), the largest von Mises
//    stress in rail and weld elements with centroid x in [min(x_a, -w/2), max(x_b, w/2)];
//  - plastic strain maxima in the weld metal (rail elements with |x| <= w/2), the
//    parent rail and the wheel, at the current state (eps_p never decreases).
// Reads the model; uses RunState::element_vm as scratch.
#pragma once

#include "cases/config/report_windows.hpp"
#include "cases/run/run_state.hpp"

#include <optional>
#include <string>

namespace rw {

struct StressPeak {
  std::optional<double> vm_Pa;  // nullopt: empty window
  std::string body;
  std::int32_t element = -1;
  double x_m = 0.0, y_m = 0.0, depth_m = 0.0;  // element centroid; x_m of a window peak = the wheel x
};

struct StressFigures {
  StressPeak before, during, after, residual;
  double plastic_weld = 0.0, plastic_rail = 0.0, plastic_wheel = 0.0;
};

StressFigures stress_figures(RunState& s, const ReportWindows& w);

}  // namespace rw
