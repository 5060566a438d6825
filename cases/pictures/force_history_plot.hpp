// The force plots of runs: vertical contact force against wheel position
// relative to the weld, the weld shape of the case filled underneath, and
// P1/P2/minimum from summary.json marked — for one run, or several runs
// overlaid with a legend (speed or weld-depth comparisons of a sweep).
// Inputs borrowed; results owned (render/line_plot.hpp's LinePlot).
#pragma once

#include "cases/config/case_config.hpp"
#include "cases/pictures/run_folder.hpp"
#include "render/force_plot.hpp"

#include <string>
#include <vector>

namespace rw::pictures {

// Running-surface offset of the case's weld [mm] at `samples` points over [x0, x1] m.
WeldProfile case_weld_profile(const CaseConfig& c, double x0_m, double x1_m, int samples = 401);

// The weld depth shown in titles: delta2 for the standard shape, the largest
// |z| of a measured profile (with its sign), 0 for none [mm].
double case_weld_depth_mm(const CaseConfig& c);

// "demo, 330 km/h, weld 0.22 mm" (speed only for a rolling case).
std::string case_caption(const CaseConfig& c);

// The run's plot: its history, its summary peaks, its weld shape.
LinePlot run_force_plot(const RunFolder& run);

struct OverlayRun {
  std::string label;   // legend entry, e.g. "300 km/h"
  History history;
};

// Several runs overlaid (distinct colours and dashes, legend top-right), the
// weld shape of `weld_case` underneath when given, no peak markers.
// Throws std::invalid_argument for no runs.
LinePlot overlay_force_plot(const std::string& title, const std::vector<OverlayRun>& runs,
                            const CaseConfig* weld_case);

}  // namespace rw::pictures
