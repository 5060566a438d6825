#include "cases/pictures/force_history_plot.hpp"

#include "mesh/weld_shape.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace rw::pictures {

namespace {

// The case's [weld] as the mesh generator's weld parameters (depths in m).
mesh::WeldParams weld_params(const WeldConfig& w) {
  mesh::WeldParams p;
  switch (w.shape) {
    case WeldShape::kStandard: p.shape = mesh::WeldShapeKind::Standard; break;
    case WeldShape::kCsv: p.shape = mesh::WeldShapeKind::Measured; break;
    case WeldShape::kNone: p.shape = mesh::WeldShapeKind::None; break;
  }
  p.long_wavelength_m = w.long_wavelength_m;
  p.long_wave_depth_m = w.long_wave_depth_mm * 1e-3;
  p.short_wavelength_m = w.short_wavelength_m;
  p.short_wave_depth_m = w.short_wave_depth_mm * 1e-3;
  for (const WeldPoint& q : w.profile_points) p.measured.push_back({q.x_m, q.z_mm * 1e-3});
  p.band_width_m = w.band_width_m;
  p.decay_depth_m = w.decay_depth_m;
  return p;
}

}  // namespace

WeldProfile case_weld_profile(const CaseConfig& c, double x0, double x1, int samples) {
  const mesh::WeldShape shape(weld_params(c.weld));
  WeldProfile w;
  for (int i = 0; i < samples; ++i) {
    const double x = x0 + (x1 - x0) * i / std::max(1, samples - 1);
    w.position_m.push_back(x);
    w.height_mm.push_back(shape(x) * 1e3);
  }
  return w;
}

double case_weld_depth_mm(const CaseConfig& c) {
  switch (c.weld.shape) {
    case WeldShape::kStandard: return c.weld.short_wave_depth_mm;
    case WeldShape::kCsv: {
      double d = 0;
      for (const WeldPoint& p : c.weld.profile_points)
        if (std::fabs(p.z_mm) > std::fabs(d)) d = p.z_mm;
      return d;
    }
    case WeldShape::kNone: break;
  }
  return 0.0;
}

std::string case_caption(const CaseConfig& c) {
  char buf[160];
  if (c.run.mode == RunMode::kRolling)
    std::snprintf(buf, sizeof buf, "%s, %.0f km/h, weld %.2f mm", c.case_info.name.c_str(), c.run.speed_kmh,
                  case_weld_depth_mm(c));
  else
    std::snprintf(buf, sizeof buf, "%s, static, weld %.2f mm", c.case_info.name.c_str(), case_weld_depth_mm(c));
  return buf;
}

LinePlot run_force_plot(const RunFolder& run) {
  const History& h = run.history;
  std::vector<ForceRun> runs{{case_caption(run.config), h.x_m, h.fz_N}};
  std::vector<ForcePeak> peaks;
  for (const SummaryPeak& p : run.peaks) peaks.push_back({p.label, p.x_m, p.force_N, 0});
  const auto [lo, hi] = std::minmax_element(h.x_m.begin(), h.x_m.end());
  std::optional<WeldProfile> weld;
  if (*hi > *lo) weld = case_weld_profile(run.config, *lo, *hi);
  LinePlot p = make_force_plot(case_caption(run.config), runs, peaks, weld);
  p.legend = LegendCorner::none;  // one run: the title says which
  return p;
}

LinePlot overlay_force_plot(const std::string& title, const std::vector<OverlayRun>& runs, const CaseConfig* weld_case) {
  if (runs.empty()) throw std::invalid_argument("overlay_force_plot: no runs to draw");
  std::vector<ForceRun> curves;
  double lo = INFINITY, hi = -INFINITY;
  for (const OverlayRun& r : runs) {
    curves.push_back({r.label, r.history.x_m, r.history.fz_N});
    for (double x : r.history.x_m) {
      lo = std::min(lo, x);
      hi = std::max(hi, x);
    }
  }
  std::optional<WeldProfile> weld;
  if (weld_case && hi > lo) weld = case_weld_profile(*weld_case, lo, hi);
  return make_force_plot(title, curves, {}, weld);
}

}  // namespace rw::pictures
