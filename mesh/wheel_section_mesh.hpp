// Structured quad mesh of the wheel cross-section in (a, r) [m]: a lateral from the
// rolling circle (+ toward the flange / back face), r radius from the axle. Regions:
// rim (skin triangle: fine skin under tread and flange, strip along the back face,
// core; fine band around the rolling circle and the contact line), plate web
// (vertical columns at the given row radii) and hub (down to the bore). The rim is
// smoothed (guarded); web and hub nodes stay on their rows.
#pragma once

#include "mesh/section_mesh.hpp"
#include "mesh/section_sizing.hpp"
#include "mesh/wheel_profile.hpp"

#include <vector>

namespace rw::mesh {

enum WheelBlock : int { kRim = 0, kWebPlate, kHub };

struct WheelGeometry {
  TreadProfile tread;
  double rolling_radius, rim_inner_radius;
  double web_lo, web_hi;  // lateral extent of the plate web
  double hub_lo, hub_hi;  // lateral extent of the hub
  double bore_radius, hub_outer_radius;
};

// web_rows: increasing radii from hub_outer_radius to rim_inner_radius (>= 2 rows).
SectionMesh mesh_wheel_section(const WheelGeometry& g, const SectionSizing& sizing, const std::vector<double>& web_rows);

}  // namespace rw::mesh
