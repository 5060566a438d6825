// The contact patch of a settled TrackModel, measured on the rail (cases/contact_report/
// README.md "Patch definition"): total normal force, patch centre and semi-axes, peak
// pressure and the subsurface von Mises maximum in the rail under the patch.
//  - Frame: the rail's inclined frame, x along the track, v across the laid crown
//    (v = y cos(cant) - z sin(cant), the upright rail's lateral coordinate), w up the
//    rail's axis (w = y sin(cant) + z cos(cant)); reference (mesh) coordinates.
//  - Semi-axes: linear least-squares fit of Hertz's ellipse p^2 = p0^2 (1 - (x - xc)^2 / a^2
//    - (v - vc)^2 / b^2) to the nodal contact pressures of the rail top at nodes with
//    p >= kPatchFitFloor x the largest nodal pressure.
//  - Peak pressure: the largest nodal pressure on the rail top.
//  - von Mises: element (one-point) stress of rail and weld-metal elements whose centroid
//    lies inside the fitted ellipse; depth = crown height w of the nearest rail-top node
//    minus the centroid's w.
// Units SI. Reads the model only (its current stress and contact state).
#pragma once

#include "cases/assembly/track_model.hpp"

#include <array>
#include <cstdint>
#include <span>

namespace rw {

// Nodes below this fraction of the peak nodal pressure stay out of the ellipse fit: the
// edge ring, where nodal pressures are smeared over a tributary area half outside the
// patch and the penalty layer softens Hertz's square-root edge.
inline constexpr double kPatchFitFloor = 0.2;

struct ContactPatch {
  std::array<double, 3> normal_force{};  // total normal contact force on the rail [N]
  double force = 0.0;                    // its magnitude [N]
  double vertical_force = 0.0;           // vertical component of the whole contact force on the wheel, + up [N]
  double centre_x = 0.0, centre_v = 0.0; // fitted ellipse centre [m]
  double a = 0.0, b = 0.0;               // fitted semi-axes along x and across (v) [m]
  double p0_fit = 0.0;                   // fitted peak pressure [Pa]
  double p_max = 0.0;                    // largest nodal pressure [Pa]
  double fit_rms = 0.0;                  // rms of (p_fit - p) over the fitted nodes / p_max
  std::int32_t nodes_in_contact = 0;     // rail-top nodes with p > 0
  std::int32_t nodes_fitted = 0;
  double spacing_x = 0.0, spacing_v = 0.0;  // mean rail-top edge lengths under the patch [m]
  double vm_max = 0.0;                   // largest von Mises stress under the patch [Pa]
  double vm_depth = 0.0;                 // its centroid depth below the crown [m]
  std::int32_t vm_element = -1;          // its mesh element id
  double plastic_strain_max = 0.0;       // largest equivalent plastic strain under the patch
  double max_penetration = 0.0;          // deepest penalty penetration [m]
};

struct PressureSample {
  double x, v;  // position [m]
  double p;     // pressure [Pa]
};
struct HertzEllipseFit {
  double xc, vc, a, b, p0;  // centre, semi-axes [m], peak [Pa]
  double rms;               // rms of (p_fit - p) over the fitted samples / the largest p
  int samples;              // samples fitted
};
// The fit on samples with p >= floor [Pa] (exact for Hertz pressures: p^2 is quadratic).
// Throws std::runtime_error for fewer than 10 such samples or a fit that is no ellipse.
HertzEllipseFit fit_hertz_ellipse(std::span<const PressureSample> samples, double floor);

// Throws std::runtime_error when the patch is not resolved: fewer than 10 fitted nodes,
// or a fit that is not an ellipse (a non-negative x^2 or v^2 coefficient).
ContactPatch measure_contact_patch(const TrackModel& tm);

}  // namespace rw
