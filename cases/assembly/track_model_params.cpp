#include "cases/assembly/track_model_params.hpp"

namespace rw {

namespace {

mesh::WeldShapeKind weld_kind(WeldShape s) {
  switch (s) {
    case WeldShape::kCsv: return mesh::WeldShapeKind::Measured;
    case WeldShape::kNone: return mesh::WeldShapeKind::None;
    case WeldShape::kStandard: break;
  }
  return mesh::WeldShapeKind::Standard;
}

// A static run has no rolling path: the mesh needs one, 1 mm long, at the rest position.
constexpr double kStaticPathM = 1e-3;

}  // namespace

mesh::TrackModelParams track_model_params(const CaseConfig& c) {
  mesh::TrackModelParams p;

  p.rail.profile = c.rail.profile.name.empty() ? "CN60" : c.rail.profile.name;
  for (const ProfilePoint& q : c.rail.profile.points) p.rail.measured_crown.push_back({q.y_m, q.z_m});
  p.rail.inclination_denominator = c.rail.inclination_denominator;
  p.rail.length_m = c.rail.length_m;
  p.rail.centre_x_m = 0.0;

  p.wheel.profile = c.wheel.profile.name.empty() ? "measured" : c.wheel.profile.name;
  for (const ProfilePoint& q : c.wheel.profile.points) p.wheel.measured_tread.push_back({q.y_m, q.z_m});
  p.wheel.rolling_radius_m = c.wheel.rolling_radius_m;
  p.wheel.rolling_circle_from_back_m = c.wheel.rolling_circle_from_back_m;
  p.wheel.rim_thickness_m = c.wheel.rim_thickness_m;
  p.wheel.web_thickness_m = c.wheel.web_thickness_m;
  p.wheel.hub_bore_radius_m = c.wheel.hub_bore_radius_m;
  p.wheel.hub_width_m = c.wheel.hub_width_m;

  const WeldConfig& w = c.weld;
  p.weld.shape = weld_kind(w.shape);
  p.weld.long_wavelength_m = w.long_wavelength_m;
  p.weld.long_wave_depth_m = w.long_wave_depth_mm * 1e-3;
  p.weld.short_wavelength_m = w.short_wavelength_m;
  p.weld.short_wave_depth_m = w.short_wave_depth_mm * 1e-3;
  for (const WeldPoint& q : w.profile_points) p.weld.measured.push_back({q.x_m, q.z_mm * 1e-3});
  p.weld.band_width_m = w.band_width_m;
  p.weld.decay_depth_m = w.decay_depth_m;

  p.fasteners.spacing_m = c.fasteners.spacing_m;
  p.fasteners.weld_offset_m = c.fasteners.weld_offset_m;
  p.fasteners.pad_length_m = c.fasteners.pad_length_m;
  p.fasteners.pad_height_m = c.fasteners.pad_height_m;

  p.slab.thickness_m = c.slab.thickness_m;
  p.slab.width_m = c.slab.width_m;

  p.run.start_x_m = c.run.start_x_m;
  p.run.end_x_m = c.run.mode == RunMode::kStatic ? c.run.start_x_m + kStaticPathM : c.run.end_x_m;

  p.mesh = mesh::mesh_preset(mesh_preset_name(c.mesh.preset));
  // The path size follows the contact size at the preset's ratio (1.25: mesh/params.cpp).
  p.mesh.path_size_m *= c.mesh.contact_size_m / p.mesh.contact_size_m;
  p.mesh.contact_size_m = c.mesh.contact_size_m;
  p.mesh.coarse_size_m = c.mesh.coarse_size_m;
  p.mesh.grading_ratio = c.mesh.grading_ratio;
  p.mesh.fine_zone_start_m = c.mesh.fine_zone_start_m;
  p.mesh.fine_zone_end_m = c.mesh.fine_zone_end_m;
  return p;
}

}  // namespace rw
