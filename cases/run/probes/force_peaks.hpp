// Force figures of a rolling run from its history rows, by the windows of
// rw::report_windows (cases/README.md "Definitions"): P1 (largest raw Fz in the
// during window), P2 (largest Fz averaged over the rows within x +- p2_smoothing/2,
// in the P2 window), force max / min and the mean before the irregularity in the
// force window, and contact loss (Fz <= 0; length with Fz interpolated linearly
// between rows). A figure of an empty window is nullopt.
#pragma once

#include "cases/config/case_config.hpp"
#include "cases/config/report_windows.hpp"
#include "cases/run/run_state.hpp"

#include <optional>
#include <span>
#include <vector>

namespace rw {

struct ForcePeak {
  std::optional<double> force_N, x_m;
};

struct ForceFigures {
  ReportWindows windows;
  ForcePeak p1, p2, max, min;
  std::optional<double> mean_before_N;
  bool contact_lost = false;
  double contact_lost_length_m = 0.0;
  std::optional<double> first_lost_x_m;
};

ForceFigures force_figures(const CaseConfig& c, std::span<const HistoryRow> rows);

}  // namespace rw
