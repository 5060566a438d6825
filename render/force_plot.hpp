// The force-history plot of railweld: vertical wheel-rail contact force
// against wheel position relative to the weld, one or several runs overlaid
// (speed or weld-depth comparisons), labelled peaks (P1, P2, minimum — found
// by the caller, not here) and the weld shape filled underneath on its own
// axis. Builds a LinePlot (line_plot.hpp); forces in N are shown in kN.
#pragma once

#include "render/line_plot.hpp"

#include <optional>
#include <string>
#include <vector>

namespace rw {

struct ForceRun {
  std::string label;                 // e.g. "300 km/h"
  std::vector<double> position_m;    // wheel position relative to the weld [m]
  std::vector<double> force_N;       // vertical contact force [N]
};

struct ForcePeak {
  std::string name;                  // e.g. "P1"; the label reads "P1 152.3 kN"
  double position_m = 0;
  double force_N = 0;
  int run = 0;                       // index of the run it belongs to (its colour)
};

// Not "WeldShape": that is the case schema's enum (cases/config/case_config.hpp), also in rw.
struct WeldProfile {
  std::vector<double> position_m;
  std::vector<double> height_mm;     // running-surface offset, positive = proud
};

// Throws std::invalid_argument if a peak refers to a missing run.
LinePlot make_force_plot(const std::string& title, const std::vector<ForceRun>& runs, const std::vector<ForcePeak>& peaks,
                         const std::optional<WeldProfile>& weld);

}  // namespace rw
