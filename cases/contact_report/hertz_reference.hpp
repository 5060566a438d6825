// The Hertz reference of a case (kernels/contact/hertz.hpp): the principal radii of
// wheel and rail at the initial contact point, from the case's profiles (not the mesh),
// and the elliptical Hertz solution for a given normal load with the case's elastic
// constants. Radii follow hertz.hpp's sign convention (+ convex, - concave, infinity
// flat); x along the track, the transverse plane is the wheel's and the laid rail's
// cross-section plane (normal to x).
#pragma once

#include "cases/assembly/track_model.hpp"
#include "cases/config/case_config.hpp"
#include "kernels/contact/hertz.hpp"

namespace rw {

// A transverse profile curvature below this [1/m] (radius above 1 km) is flat: a cone.
inline constexpr double kFlatCurvature = 1e-3;

struct ContactRadii {
  double wheel_rolling = 0.0;     // wheel, x-z plane: r (1 + r'^2)^(1/2) at the contact, r the tread radius [m]
  double wheel_transverse = 0.0;  // wheel tread profile at the contact [m]
  double rail_crown = 0.0;        // rail crown at the contact [m]
  double wheel_contact_a = 0.0;   // contact on the tread: lateral from the rolling circle [m]
  double rail_contact_v = 0.0;    // contact on the upright rail: lateral from the axis [m]
};

// At the mesh's initial (zero-gap) contact point tm.mesh.wheel.
ContactRadii contact_radii(const CaseConfig& c, const TrackModel& tm);

struct HertzReference {
  HertzContact contact;
  HertzSubsurfaceMax von_mises;  // in the rail (its Poisson ratio)
};

// Throws std::invalid_argument (hertz.hpp) when the relative curvature is not positive
// in both planes, e.g. a hollow tread more conformal than the crown.
HertzReference hertz_reference(const CaseConfig& c, const ContactRadii& r, double normal_load_N);

}  // namespace rw
