#include "cases/run/probes/force_peaks.hpp"

#include <cmath>

namespace rw {

namespace {

void take_max(ForcePeak& p, double f, double x) {
  if (!p.force_N || f > *p.force_N) p.force_N = f, p.x_m = x;
}

// Length of [x0, x1] over which the linear interpolation of f0 -> f1 is <= 0.
double nonpositive_length(double x0, double f0, double x1, double f1) {
  if (f0 <= 0 && f1 <= 0) return x1 - x0;
  if (f0 > 0 && f1 > 0) return 0.0;
  const double xc = x0 + (x1 - x0) * f0 / (f0 - f1);
  return f0 <= 0 ? xc - x0 : x1 - xc;
}

}  // namespace

ForceFigures force_figures(const CaseConfig& c, std::span<const HistoryRow> rows) {
  std::vector<double> x(rows.size()), fz(rows.size());
  for (std::size_t i = 0; i < rows.size(); ++i) x[i] = rows[i].x_m, fz[i] = rows[i].fz_N;
  ForceFigures out;
  out.windows = report_windows(c, find_landing_x(c, x, fz));
  const ReportWindows& w = out.windows;
  double before_sum = 0.0;
  std::size_t before_n = 0;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    if (w.force.contains(x[i])) {
      take_max(out.max, fz[i], x[i]);
      if (!out.min.force_N || fz[i] < *out.min.force_N) out.min.force_N = fz[i], out.min.x_m = x[i];
      if (fz[i] <= 0) {
        out.contact_lost = true;
        if (!out.first_lost_x_m) out.first_lost_x_m = x[i];
      }
      if (i > 0 && w.force.contains(x[i - 1])) out.contact_lost_length_m += nonpositive_length(x[i - 1], fz[i - 1], x[i], fz[i]);
    }
    if (w.before.contains(x[i])) before_sum += fz[i], ++before_n;
    if (w.during.contains(x[i])) take_max(out.p1, fz[i], x[i]);
    if (w.p2.contains(x[i])) {
      double sum = 0.0;
      std::size_t n = 0;
      for (std::size_t j = 0; j < rows.size(); ++j)
        if (std::abs(x[j] - x[i]) <= 0.5 * w.p2_smoothing_m) sum += fz[j], ++n;
      take_max(out.p2, sum / static_cast<double>(n), x[i]);
    }
  }
  if (before_n > 0) out.mean_before_N = before_sum / static_cast<double>(before_n);
  return out;
}

}  // namespace rw
