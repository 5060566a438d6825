#include "render/force_plot.hpp"

#include <cstdio>
#include <stdexcept>

namespace rw {

LinePlot make_force_plot(const std::string& title, const std::vector<ForceRun>& runs, const std::vector<ForcePeak>& peaks,
                         const std::optional<WeldProfile>& weld) {
  LinePlot p;
  p.title = title;
  p.x_axis.label = "Wheel position relative to the weld [m]";
  p.y_axis.label = "Vertical contact force [kN]";
  for (const ForceRun& r : runs) {
    PlotSeries s;
    s.label = r.label;
    s.x = r.position_m;
    s.y.reserve(r.force_N.size());
    for (double f : r.force_N) s.y.push_back(f * 1e-3);
    p.series.push_back(std::move(s));
  }
  for (const ForcePeak& k : peaks) {
    if (k.run < 0 || static_cast<std::size_t>(k.run) >= runs.size())
      throw std::invalid_argument("render: force peak '" + k.name + "' refers to run " + std::to_string(k.run) +
                                  ", but there are " + std::to_string(runs.size()) + " runs");
    char label[96];
    std::snprintf(label, sizeof label, "%s %.1f kN", k.name.c_str(), k.force_N * 1e-3);
    // Maxima get a triangle, minima a diamond, so P1/P2 and a minimum read apart at a glance.
    const bool is_min = k.name.find("min") != std::string::npos || k.name.find("Min") != std::string::npos;
    p.markers.push_back({label, k.position_m, k.force_N * 1e-3, is_min ? Marker::diamond : Marker::triangle,
                         series_color(k.run)});
  }
  if (weld) {
    FilledCurve u;
    u.label = "weld shape";
    u.axis_label = "Weld shape [mm]";
    u.x = weld->position_m;
    u.y = weld->height_mm;
    p.underlay = std::move(u);
  }
  return p;
}

}  // namespace rw
