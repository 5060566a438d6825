#include "cases/contact_report/hertz_reference.hpp"

#include "cases/assembly/track_model_params.hpp"
#include "mesh/rail_profile.hpp"
#include "mesh/wheel_profile.hpp"

#include <cmath>
#include <functional>
#include <limits>

namespace rw {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kStep = 2e-4;  // finite-difference step on the profiles [m]

// Signed radius of a curve g(s), positive where it bends toward -g (a convex running surface).
double convex_radius(const std::function<double(double)>& g, double s) {
  const double d1 = (g(s + kStep) - g(s - kStep)) / (2 * kStep);
  const double d2 = (g(s + kStep) - 2 * g(s) + g(s - kStep)) / (kStep * kStep);
  const double k = -d2 / std::pow(1 + d1 * d1, 1.5);
  return std::abs(k) < kFlatCurvature ? kInf : 1 / k;
}

}  // namespace

ContactRadii contact_radii(const CaseConfig& c, const TrackModel& tm) {
  const mesh::TrackModelParams p = track_model_params(c);
  const mesh::WheelParams& w = p.wheel;
  const double a_back = w.rolling_circle_from_back_m, a_front = a_back - w.rim_width_m;
  const mesh::TreadProfile tread =
      w.profile == "measured" ? mesh::TreadProfile::from_points(w.measured_tread, a_front, a_back)
                              : mesh::TreadProfile::from_table(mesh::wheel_profile_table(w.profile), a_front, a_back);
  const mesh::RailSection rail = mesh::build_rail_section(mesh::rail_drawing(p.rail.profile), p.rail.measured_crown);

  ContactRadii r;
  r.wheel_contact_a = tm.mesh.wheel.contact_point[1] - tm.mesh.wheel.rolling_plane_y;
  r.rail_contact_v = tm.mesh.wheel.contact_rail_v;
  const double slope = tread.slope(r.wheel_contact_a);
  r.wheel_rolling = (w.rolling_radius_m + tread.offset(r.wheel_contact_a)) * std::sqrt(1 + slope * slope);
  // The tread's running surface is the wheel's lowest line: it bends toward -offset when convex.
  r.wheel_transverse = convex_radius([&](double a) { return tread.offset(a); }, r.wheel_contact_a);
  r.rail_crown = convex_radius([&](double v) { return rail.crown_height(v); }, r.rail_contact_v);
  return r;
}

HertzReference hertz_reference(const CaseConfig& c, const ContactRadii& r, double normal_load_N) {
  const HertzBody wheel{r.wheel_rolling, r.wheel_transverse, c.materials.wheel.E_Pa, c.materials.wheel.poisson};
  const HertzBody rail{kInf, r.rail_crown, c.materials.rail.E_Pa, c.materials.rail.poisson};
  HertzReference h;
  h.contact = hertzContact(wheel, rail, normal_load_N);
  h.von_mises = hertzVonMisesMax(h.contact, c.materials.rail.poisson);
  return h;
}

}  // namespace rw
