#include "cases/run/probes/stress_figures.hpp"

#include "cases/run/probes/element_stress.hpp"
#include "cases/run/probes/running_surface_depth.hpp"

#include <algorithm>
#include <cmath>

namespace rw {

namespace {

void fill_location(const TrackModel& m, StressPeak& p) {
  p.body = element_body(m, p.element);
  p.depth_m = running_surface_depth_m(m, p.element);
}

StressPeak window_peak(const RunState& s, const NumberRange& r) {
  StressPeak p;
  for (const HistoryRow& row : s.history)
    if (r.contains(row.x_m) && (!p.vm_Pa || row.vm_max_Pa > *p.vm_Pa)) {
      p.vm_Pa = row.vm_max_Pa, p.element = row.vm_element, p.x_m = row.x_m, p.y_m = row.vm_y_m;
    }
  if (p.vm_Pa) fill_location(s.model, p);
  return p;
}

}  // namespace

StressFigures stress_figures(RunState& s, const ReportWindows& w) {
  StressFigures f;
  f.before = window_peak(s, w.before);
  f.during = window_peak(s, w.during);
  f.after = window_peak(s, w.after);

  const TrackModel& m = s.model;
  const double half_band = 0.5 * s.config.weld.band_width_m;
  const double lo = std::min(w.irregularity.from_m, -half_band), hi = std::max(w.irregularity.to_m, half_band);
  element_von_mises(m, s.element_vm);
  for (std::size_t b = 0; b < m.domain->blocks.size(); ++b) {
    const HexBlock& k = m.domain->blocks[b];
    for (std::size_t e = 0; e < k.count; ++e) {
      const std::int32_t id = mesh_element(m, b, e);
      const mesh::Index part = m.mesh.part[static_cast<std::size_t>(id)];
      if (part == mesh::kPartSlab) continue;
      if (part == mesh::kPartWheel) {
        f.plastic_wheel = std::max(f.plastic_wheel, k.eps_p[e]);
        continue;
      }
      const std::array<double, 3> c = element_reference_centroid(m, id);
      if (std::abs(c[0]) <= half_band) f.plastic_weld = std::max(f.plastic_weld, k.eps_p[e]);
      else f.plastic_rail = std::max(f.plastic_rail, k.eps_p[e]);
      const double vm = s.element_vm[static_cast<std::size_t>(id)];
      if (c[0] >= lo && c[0] <= hi && (!f.residual.vm_Pa || vm > *f.residual.vm_Pa)) {
        f.residual.vm_Pa = vm, f.residual.element = id, f.residual.x_m = c[0], f.residual.y_m = c[1];
      }
    }
  }
  if (f.residual.vm_Pa) fill_location(m, f.residual);
  return f;
}

}  // namespace rw
