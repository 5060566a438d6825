#include "mesh/params.hpp"

#include "mesh/mesh_error.hpp"
#include "mesh/rail_profile.hpp"
#include "mesh/wheel_profile.hpp"

#include <cmath>
#include <initializer_list>
#include <utility>
#include <sstream>

namespace rw::mesh {

namespace {

// Preset table: sizes in metres (see mesh/README.md for the resulting meshes).
struct Preset {
  const char* name;
  double contact, path, coarse, section, slab, fine_depth, path_depth;
};
// Path size 1.25 x contact size (wheel polygon ripple path^2 / 8R <= 11 um at
// R = 0.43 m); coarse: <= 60k elements, hence 5 mm contact elements.
constexpr Preset kPresets[] = {
    {"coarse", 5e-3, 6.25e-3, 0.1, 25e-3, 0.15, 5e-3, 10e-3},
    {"medium", 2.5e-3, 3.125e-3, 0.06, 12e-3, 0.1, 5e-3, 10e-3},
    {"paper", 1.5e-3, 1.875e-3, 0.04, 8e-3, 0.06, 6e-3, 12e-3},
};

}  // namespace

MeshControls mesh_preset(std::string_view name) {
  for (const Preset& p : kPresets) {
    if (name != p.name) continue;
    MeshControls m;
    m.preset = p.name;
    m.contact_size_m = p.contact;
    m.path_size_m = p.path;
    m.coarse_size_m = p.coarse;
    m.section_size_m = p.section;
    m.slab_size_m = p.slab;
    m.fine_depth_m = p.fine_depth;
    m.path_depth_m = p.path_depth;
    return m;
  }
  throw MeshError("mesh.preset = \"" + std::string(name) + "\": unknown preset (expected coarse, medium or paper)");
}

namespace {

struct Checker {
  void positive(const char* name, double v) {
    if (!(v > 0) || !std::isfinite(v)) fail(name, v, "a positive number");
  }
  void positive(std::initializer_list<std::pair<const char*, double>> list) {
    for (const auto& [name, v] : list) positive(name, v);
  }
  void non_negative(const char* name, double v) {
    if (!(v >= 0) || !std::isfinite(v)) fail(name, v, "a number >= 0");
  }
  void finite(const char* name, double v) {
    if (!std::isfinite(v)) fail(name, v, "a finite number");
  }
  [[noreturn]] void fail(const char* name, double v, const std::string& expected) {
    std::ostringstream os;
    os << name << " = " << v << ": expected " << expected;
    throw MeshError(os.str());
  }
};

}  // namespace

void validate(const TrackModelParams& p) {
  Checker c;
  const RailDrawing& rail = rail_drawing(p.rail.profile);
  const MeshControls& m = p.mesh;
  c.positive({{"mesh.contact_size_m", m.contact_size_m},
              {"mesh.coarse_size_m", m.coarse_size_m},
              {"mesh.path_size_m", m.path_size_m},
              {"mesh.section_size_m", m.section_size_m},
              {"mesh.slab_size_m", m.slab_size_m},
              {"mesh.fine_band_half_width_m", m.fine_band_half_width_m},
              {"mesh.fine_depth_m", m.fine_depth_m},
              {"mesh.path_depth_m", m.path_depth_m}});
  c.non_negative("mesh.path_margin_m", m.path_margin_m);
  c.finite("mesh.fine_zone_start_m", m.fine_zone_start_m);
  c.finite("mesh.fine_zone_end_m", m.fine_zone_end_m);
  if (!(m.grading_ratio > 1.0 && m.grading_ratio <= 3.0)) c.fail("mesh.grading_ratio", m.grading_ratio, "a ratio in (1, 3]");
  const double head = rail.head_width * 1e-3;
  if (m.contact_size_m > head / 10) {
    c.fail("mesh.contact_size_m", m.contact_size_m,
           "at most a tenth of the " + rail.name + " rail head width (" + std::to_string(head) +
               " m): the head's mapped blocks need several elements across the crown and the jaws");
  }
  // The rolled path is meshed at about the contact size (presets: 1.25 x). At 2 x
  // the wheel's polygon ripple path^2 / 8R is <= 62 um (contact size <= 7.3 mm, a
  // tenth of the head), a fraction of the weld depths it must not mask; larger
  // paths also make the transition row under the path (>= half the path size) too
  // tall for thin rims (4.3 x threw on a 52 mm rim).
  if (m.path_size_m < m.contact_size_m || m.path_size_m > kMaxPathToContact * m.contact_size_m) {
    c.fail("mesh.path_size_m", m.path_size_m,
           "in [mesh.contact_size_m, " + std::to_string(static_cast<int>(kMaxPathToContact)) + " x mesh.contact_size_m] = [" +
               std::to_string(m.contact_size_m) + ", " + std::to_string(kMaxPathToContact * m.contact_size_m) + "] m");
  }
  if (m.coarse_size_m < m.path_size_m) c.fail("mesh.coarse_size_m", m.coarse_size_m, ">= mesh.path_size_m");
  if (m.section_size_m < m.contact_size_m) c.fail("mesh.section_size_m", m.section_size_m, ">= mesh.contact_size_m");
  if (m.path_depth_m > 0.5 * rail.head_height * 1e-3) {
    c.fail("mesh.path_depth_m", m.path_depth_m, "at most half the " + rail.name + " rail head height");
  }
  if (m.fine_zone_end_m <= m.fine_zone_start_m) c.fail("mesh.fine_zone_end_m", m.fine_zone_end_m, "> mesh.fine_zone_start_m");

  c.non_negative("rail.inclination_denominator", p.rail.inclination_denominator);
  if (p.rail.inclination_denominator > 0 && p.rail.inclination_denominator < 5) {
    c.fail("rail.inclination_denominator", p.rail.inclination_denominator, "0 (upright) or >= 5");
  }
  c.positive("rail.length_m", p.rail.length_m);
  c.finite("rail.centre_x_m", p.rail.centre_x_m);
  const double x0 = p.rail.centre_x_m - p.rail.length_m / 2, x1 = p.rail.centre_x_m + p.rail.length_m / 2;

  const WeldParams& w = p.weld;
  c.positive("weld.band_width_m", w.band_width_m);
  c.positive("weld.decay_depth_m", w.decay_depth_m);
  if (w.band_width_m / 2 > std::min(-x0, x1)) {
    c.fail("weld.band_width_m", w.band_width_m, "a weld band inside the rail (rail from x = " + std::to_string(x0) +
                                                     " to " + std::to_string(x1) + " m)");
  }
  if (w.decay_depth_m > 0.3 * rail.head_height * 1e-3) {
    c.fail("weld.decay_depth_m", w.decay_depth_m, "at most 30 % of the rail head height");
  }
  if (w.shape == WeldShapeKind::Standard) {
    c.positive("weld.long_wavelength_m", w.long_wavelength_m);
    c.positive("weld.short_wavelength_m", w.short_wavelength_m);
    c.finite("weld.long_wave_depth_m", w.long_wave_depth_m);
    c.finite("weld.short_wave_depth_m", w.short_wave_depth_m);
    if (w.short_wavelength_m >= w.long_wavelength_m) c.fail("weld.short_wavelength_m", w.short_wavelength_m, "< weld.long_wavelength_m");
    if (w.long_wavelength_m > p.rail.length_m) c.fail("weld.long_wavelength_m", w.long_wavelength_m, "<= rail.length_m (the weld shape must fit on the rail)");
    if (std::abs(w.long_wave_depth_m) + std::abs(w.short_wave_depth_m) > w.decay_depth_m / 2) {
      c.fail("weld.short_wave_depth_m", w.short_wave_depth_m, "a total weld depth below half of weld.decay_depth_m");
    }
  } else if (w.shape == WeldShapeKind::Measured) {
    if (w.measured.size() < 2) c.fail("weld.measured (points)", static_cast<double>(w.measured.size()), "at least 2 points");
    for (const Point2& q : w.measured) {
      if (std::abs(q[1]) > w.decay_depth_m / 2) c.fail("weld.measured z", q[1], "|z| below half of weld.decay_depth_m");
    }
  }

  const RunParams& r = p.run;
  c.finite("run.start_x_m", r.start_x_m);
  c.finite("run.end_x_m", r.end_x_m);
  if (r.end_x_m <= r.start_x_m) c.fail("run.end_x_m", r.end_x_m, "> run.start_x_m");
  const double reach = m.path_margin_m + 0.05;
  if (r.start_x_m - reach < x0 || r.end_x_m + reach > x1) {
    c.fail("run.end_x_m", r.end_x_m, "a rolling path from run.start_x_m = " + std::to_string(r.start_x_m) +
                                         " m that, extended by " + std::to_string(reach) +
                                         " m at both ends, lies on the rail (x from " + std::to_string(x0) + " to " +
                                         std::to_string(x1) + " m)");
  }

  const FastenerParams& f = p.fasteners;
  c.positive("fasteners.spacing_m", f.spacing_m);
  c.positive("fasteners.pad_length_m", f.pad_length_m);
  c.positive("fasteners.pad_height_m", f.pad_height_m);
  c.finite("fasteners.weld_offset_m", f.weld_offset_m);
  if (f.pad_length_m >= f.spacing_m) c.fail("fasteners.pad_length_m", f.pad_length_m, "< fasteners.spacing_m");
  if (f.pad_length_m > p.rail.length_m) c.fail("fasteners.pad_length_m", f.pad_length_m, "<= rail.length_m");

  const SlabParams& s = p.slab;
  c.positive("slab.thickness_m", s.thickness_m);
  c.positive("slab.width_m", s.width_m);
  const double foot = rail.foot_width * 1e-3;
  if (s.track_centre_offset_m < foot / 2) c.fail("slab.track_centre_offset_m", s.track_centre_offset_m, ">= half the rail foot width");
  if (s.width_m < s.track_centre_offset_m + foot / 2) {
    c.fail("slab.width_m", s.width_m, "a slab reaching past the rail foot (>= track_centre_offset_m + foot width / 2)");
  }

  const WheelParams& wh = p.wheel;
  c.positive({{"wheel.rolling_radius_m", wh.rolling_radius_m},
              {"wheel.rolling_circle_from_back_m", wh.rolling_circle_from_back_m},
              {"wheel.rim_width_m", wh.rim_width_m},
              {"wheel.rim_thickness_m", wh.rim_thickness_m},
              {"wheel.web_thickness_m", wh.web_thickness_m},
              {"wheel.hub_bore_radius_m", wh.hub_bore_radius_m},
              {"wheel.hub_outer_radius_m", wh.hub_outer_radius_m},
              {"wheel.hub_width_m", wh.hub_width_m}});
  if (wh.rolling_circle_from_back_m >= wh.rim_width_m) c.fail("wheel.rolling_circle_from_back_m", wh.rolling_circle_from_back_m, "< wheel.rim_width_m");
  if (wh.web_thickness_m >= wh.rim_width_m) c.fail("wheel.web_thickness_m", wh.web_thickness_m, "< wheel.rim_width_m");
  if (wh.hub_width_m <= wh.web_thickness_m) c.fail("wheel.hub_width_m", wh.hub_width_m, "> wheel.web_thickness_m");
  if (wh.hub_bore_radius_m >= wh.hub_outer_radius_m) c.fail("wheel.hub_bore_radius_m", wh.hub_bore_radius_m, "< wheel.hub_outer_radius_m");
  if (wh.hub_outer_radius_m >= wh.rolling_radius_m - wh.rim_thickness_m - 2 * m.contact_size_m) {
    c.fail("wheel.hub_outer_radius_m", wh.hub_outer_radius_m, "well below the rim inner radius (rolling radius - rim thickness)");
  }
  if (wh.rim_thickness_m < 4 * m.contact_size_m) c.fail("wheel.rim_thickness_m", wh.rim_thickness_m, ">= 4 x mesh.contact_size_m");
  if (wh.profile == "measured") {
    if (wh.measured_tread.size() < 2) c.fail("wheel.measured_tread (points)", static_cast<double>(wh.measured_tread.size()), "at least 2 points");
  } else {
    wheel_profile_table(wh.profile);  // throws for unknown names
  }
}

}  // namespace rw::mesh
