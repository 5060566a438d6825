#include "cases/sweep/sweep_pictures.hpp"

#include "cases/pictures/force_history_plot.hpp"
#include "cases/pictures/run_layout.hpp"
#include "render/canvas.hpp"
#include "render/contour_plot.hpp"
#include "render/line_plot.hpp"
#include "render/png_io.hpp"
#include "render/surface_plot.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <optional>
#include <set>

namespace rw::sweep {

namespace fs = std::filesystem;

namespace {

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

struct Context {
  const std::vector<PlannedRun>& runs;
  const std::vector<RunResult>& results;
  std::vector<std::optional<pictures::History>> histories;  // of the complete runs
  const fs::path& dir;
  Font& font;
  SweepPictures& out;

  void save(const Image& image, const std::string& file, const std::string& caption) {
    write_png((dir / file).string(), image);
    out.written.push_back({file, caption});
  }
};

// Force overlays: one picture per value of `by` (depth or speed), one curve per run.
void force_overlays(Context& c, bool by_depth) {
  std::map<double, std::vector<std::size_t>> groups;
  for (std::size_t i = 0; i < c.results.size(); ++i)
    if (c.histories[i]) groups[by_depth ? c.results[i].weld_depth_mm : c.results[i].speed_kmh].push_back(i);
  for (auto& [value, members] : groups) {
    std::sort(members.begin(), members.end(), [&](std::size_t a, std::size_t b) {
      return by_depth ? c.results[a].speed_kmh < c.results[b].speed_kmh
                      : c.results[a].weld_depth_mm < c.results[b].weld_depth_mm;
    });
    std::vector<pictures::OverlayRun> curves;
    for (std::size_t i : members)
      curves.push_back({by_depth ? num(c.results[i].speed_kmh) + " km/h" : "δ2 = " + num(c.results[i].weld_depth_mm) + " mm",
                        *c.histories[i]});
    const std::string what = by_depth ? "δ2 = " + num(value) + " mm" : num(value) + " km/h";
    const std::string title = "Vertical wheel/rail force, " + what + (by_depth ? ", all speeds" : ", all weld depths");
    // Runs of one depth share the weld shape; runs of one speed do not, so no underlay.
    const LinePlot plot = pictures::overlay_force_plot(title, curves, by_depth ? &c.runs[members.front()].config : nullptr);
    const std::string file = by_depth ? "force_depth_" + num(value) + "mm.png" : "force_speed_" + num(value) + "kmh.png";
    c.save(render_line_plot(plot, c.font, kSweepPlotWidth, kSweepPlotHeight), file,
           "Force against wheel position, " + what + ": one curve per " + (by_depth ? "speed" : "weld depth"));
  }
}

void min_force_plot(Context& c) {
  std::map<double, std::vector<std::pair<double, double>>> by_depth;  // depth -> (V, Fmin)
  double v_lo = INFINITY, v_hi = -INFINITY;
  for (const RunResult& r : c.results)
    if (r.complete() && r.min_kN) {
      by_depth[r.weld_depth_mm].push_back({r.speed_kmh, *r.min_kN});
      v_lo = std::min(v_lo, r.speed_kmh);
      v_hi = std::max(v_hi, r.speed_kmh);
    }
  LinePlot p;
  p.title = "Minimum wheel/rail force against speed";
  p.x_axis.label = "Speed V [km/h]";
  p.y_axis.label = "Minimum vertical force [kN]";
  p.legend = LegendCorner::bottom_left;
  int k = 0;
  for (auto& [depth, pts] : by_depth) {
    std::sort(pts.begin(), pts.end());
    PlotSeries s;
    s.label = "δ2 = " + num(depth) + " mm";
    for (const auto& [v, f] : pts) {
      s.x.push_back(v);
      s.y.push_back(f);
      p.markers.push_back({"", v, f, Marker::circle, series_color(k)});
    }
    ++k;
    if (s.x.size() >= 2) p.series.push_back(std::move(s));
  }
  if (p.series.empty() || !(v_hi > v_lo)) {
    c.out.notes.push_back("minimum force against speed: left out (needs complete runs at 2 speeds or more)");
    return;
  }
  p.series.push_back({"zero force: contact lost", {v_lo, v_hi}, {0.0, 0.0}, kBlack, Dash::solid, 0});
  c.save(render_line_plot(p, c.font, kSweepPlotWidth, kSweepPlotHeight), "min_force_vs_speed.png",
         "Minimum vertical force against speed, one curve per weld depth; at or below the zero line the wheel "
         "loses contact");
}

// The measured F_max on the (D, V) grid of complete runs, or false when a grid point is
// missing or has several runs (a third swept key).
bool measured_grid(const std::vector<RunResult>& results, GridField& g) {
  std::set<double> ds, vs;
  for (const RunResult& r : results) {
    ds.insert(r.weld_depth_mm);
    vs.insert(r.speed_kmh);
  }
  if (ds.size() < 2 || vs.size() < 2) return false;
  g.x.assign(ds.begin(), ds.end());
  g.y.assign(vs.begin(), vs.end());
  g.values.assign(g.x.size() * g.y.size(), NAN);
  if (results.size() != g.values.size()) return false;
  for (const RunResult& r : results) {
    if (!r.complete() || !r.max_kN) continue;
    const auto i = std::lower_bound(g.x.begin(), g.x.end(), r.weld_depth_mm) - g.x.begin();
    const auto j = std::lower_bound(g.y.begin(), g.y.end(), r.speed_kmh) - g.y.begin();
    g.values[static_cast<std::size_t>(j) * g.x.size() + static_cast<std::size_t>(i)] = *r.max_kN;
  }
  return std::all_of(g.values.begin(), g.values.end(), [](double v) { return std::isfinite(v); });
}

GridField fit_grid(const LawFit& fit, double d0, double d1, double v0, double v1, int n) {
  GridField g;
  for (int i = 0; i < n; ++i) {
    g.x.push_back(d0 + (d1 - d0) * i / (n - 1));
    g.y.push_back(v0 + (v1 - v0) * i / (n - 1));
  }
  for (double v : g.y)
    for (double d : g.x) g.values.push_back(fit.eval(d, v));
  return g;
}

void contour_map(Context& c, const LawFit& fit, double fit_min_speed, double limit) {
  ContourPlot p;
  if (!measured_grid(c.results, p.field)) {
    c.out.notes.push_back("F_max contour map: left out (needs exactly one complete run at every (D, V) point of a "
                          "grid of at least 2 depths x 2 speeds)");
    return;
  }
  const ValueRange vr = value_range(std::span<const double>(p.field.values));
  const AxisRange nice = nice_range(vr.min, vr.max, 10);
  const int bands = std::clamp(static_cast<int>(std::lround((nice.max - nice.min) / nice_ticks(nice.min, nice.max, 10).step)), 2, 16);
  p.color_map = make_color_map("fe_classic", bands, nice.min, nice.max);
  p.title = "Peak vertical force F_max over weld depth and speed";
  p.x_axis = {"Weld depth δ2 D [mm]", p.field.x.front(), p.field.x.back()};
  p.y_axis = {"Speed V [km/h]", p.field.y.front(), p.field.y.back()};
  p.legend.title = "F_max";
  p.legend.unit = "kN";
  p.isolines = false;
  if (limit > nice.min && limit < nice.max) p.highlight_levels = {limit};
  for (const RunResult& r : c.results) p.points.push_back({"", r.weld_depth_mm, r.speed_kmh, Marker::circle, kBlack});
  const int fp = kSweepPlotHeight / 30;
  p.plot_area = PixelRect{7 * fp, 3 * fp, kSweepPlotWidth - 12 * fp, kSweepPlotHeight - 4 * fp};
  Image image = render_contour_plot(p, c.font, kSweepPlotWidth, kSweepPlotHeight);
  std::string caption = "Measured F_max (colour bands, linear between the runs: dots)";
  const double v0 = std::max(fit_min_speed, p.field.y.front());
  if (fit.fitted && v0 < p.field.y.back()) {
    // The fitted law's isolines at the band boundaries, dashed, over the speeds it was fitted on.
    const PlotFrame f(*p.plot_area, {p.field.x.front(), p.field.x.back()}, {p.field.y.front(), p.field.y.back()});
    const GridField law = fit_grid(fit, p.field.x.front(), p.field.x.back(), v0, p.field.y.back(), 41);
    Canvas canvas(image);
    canvas.set_clip(p.plot_area->x0, p.plot_area->y0, p.plot_area->x1, p.plot_area->y1);
    for (int k = 1; k < p.color_map.bands(); ++k) {
      const std::vector<double> seg = grid_isoline(law, p.color_map.boundary(k));
      for (std::size_t s = 0; s + 3 < seg.size(); s += 4)
        canvas.line(f.map(seg[s], seg[s + 1]), f.map(seg[s + 2], seg[s + 3]), 1.5, kBlack, Dash::dashed);
    }
    caption += "; dashed: isolines of the fitted law at the band boundaries, V >= " + num(v0) + " km/h";
  }
  if (!p.highlight_levels.empty()) caption += "; thick: the " + num(limit) + " kN limit";
  c.save(image, "fmax_contour.png", caption);
}

void surface(Context& c, const LawFit& fit) {
  if (!fit.fitted) {
    c.out.notes.push_back("fitted-law surface: left out (F_max not fitted: " + fit.reason + ")");
    return;
  }
  double d0 = INFINITY, d1 = -INFINITY, v0 = INFINITY, v1 = -INFINITY;
  for (const FitPoint& q : fit.points) {
    d0 = std::min(d0, q.depth_mm);
    d1 = std::max(d1, q.depth_mm);
    v0 = std::min(v0, q.speed_kmh);
    v1 = std::max(v1, q.speed_kmh);
  }
  SurfacePlot p;
  p.field = fit_grid(fit, d0, d1, v0, v1, 21);
  std::vector<double> all = p.field.values;
  for (const FitPoint& q : fit.points) {
    p.points.push_back({q.depth_mm, q.speed_kmh, q.force_kN, kBlack});
    all.push_back(q.force_kN);
  }
  const ValueRange vr = value_range(std::span<const double>(all));
  const AxisRange nice = nice_range(vr.min, vr.max, 10);
  p.color_map = make_color_map("fe_classic", 10, nice.min, nice.max);
  p.title = "Fitted law F_max(D, V) and the runs it was fitted on";
  p.x_axis.label = "D [mm]";
  p.y_axis.label = "V [km/h]";
  p.z_axis.label = "F_max [kN]";
  p.legend.title = "F_max";
  p.legend.unit = "kN";
  c.save(render_surface_plot(p, c.font, kSweepPlotWidth, kSweepPlotHeight), "fmax_surface.png",
         "The fitted law as a surface over the fitted runs' (D, V) range; black points: the runs' measured F_max");
}

}  // namespace

SweepPictures write_sweep_pictures(const std::vector<PlannedRun>& runs, const std::vector<RunResult>& results,
                                   const LawFit& fmax_fit, double fit_min_speed_kmh, double force_limit_kN,
                                   const fs::path& images_dir, Font& font) {
  SweepPictures out;
  fs::create_directories(images_dir);
  Context c{runs, results, {}, images_dir, font, out};
  for (std::size_t i = 0; i < results.size(); ++i) {
    c.histories.emplace_back();
    if (!results[i].complete()) continue;
    try {
      c.histories.back() = pictures::read_history(runs[i].dir / pictures::kHistoryFile);
    } catch (const std::exception& e) {
      out.notes.push_back("force overlays: run " + results[i].id + " left out: " + e.what());
    }
  }
  force_overlays(c, true);
  force_overlays(c, false);
  min_force_plot(c);
  contour_map(c, fmax_fit, fit_min_speed_kmh, force_limit_kN);
  surface(c, fmax_fit);
  if (out.written.empty() && std::none_of(results.begin(), results.end(), [](const RunResult& r) { return r.complete(); }))
    out.notes.push_back("no complete run: no force pictures");
  return out;
}

}  // namespace rw::sweep
