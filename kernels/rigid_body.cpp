#include "kernels/rigid_body.hpp"

#include "kernels/format.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <unordered_set>

namespace rw {

namespace {

Vec3 mul(const Mat3& a, const Vec3& v) {
  return {a[0] * v[0] + a[1] * v[1] + a[2] * v[2], a[3] * v[0] + a[4] * v[1] + a[5] * v[2],
          a[6] * v[0] + a[7] * v[1] + a[8] * v[2]};
}

Mat3 mul(const Mat3& a, const Mat3& b) {
  Mat3 c{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) c[3 * i + j] = a[3 * i] * b[j] + a[3 * i + 1] * b[3 + j] + a[3 * i + 2] * b[6 + j];
  return c;
}

Mat3 transpose(const Mat3& a) { return {a[0], a[3], a[6], a[1], a[4], a[7], a[2], a[5], a[8]}; }

Vec3 cross(const Vec3& a, const Vec3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}

double dot(const Vec3& a, const Vec3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

// Rotation by the rotation vector th (Rodrigues).
Mat3 rotation(const Vec3& th) {
  const double t2 = dot(th, th);
  const double t = std::sqrt(t2);
  // sin(t)/t and (1 - cos t)/t^2, by series near 0.
  const double s = t < 1e-4 ? 1.0 - t2 / 6.0 : std::sin(t) / t;
  const double c = t < 1e-4 ? 0.5 - t2 / 24.0 : (1.0 - std::cos(t)) / t2;
  const Mat3 k{0, -th[2], th[1], th[2], 0, -th[0], -th[1], th[0], 0};
  const Mat3 k2 = mul(k, k);
  Mat3 r{};
  for (int i = 0; i < 9; ++i) r[i] = (i % 4 == 0 ? 1.0 : 0.0) + s * k[i] + c * k2[i];
  return r;
}

// Solves a x = r (3x3) by Cramer's rule; false when singular relative to its scale.
bool solve3(const Mat3& a, const Vec3& r, Vec3& x) {
  const double c00 = a[4] * a[8] - a[5] * a[7], c01 = a[5] * a[6] - a[3] * a[8], c02 = a[3] * a[7] - a[4] * a[6];
  const double det = a[0] * c00 + a[1] * c01 + a[2] * c02;
  double scale = 0.0;
  for (double v : a) scale = std::max(scale, std::abs(v));
  if (!(std::abs(det) > 1e-12 * scale * scale * scale)) return false;
  const Mat3 inv{c00, a[2] * a[7] - a[1] * a[8], a[1] * a[5] - a[2] * a[4],
                 c01, a[0] * a[8] - a[2] * a[6], a[2] * a[3] - a[0] * a[5],
                 c02, a[1] * a[6] - a[0] * a[7], a[0] * a[4] - a[1] * a[3]};
  x = mul(inv, r);
  for (double& v : x) v /= det;
  return true;
}

}  // namespace

void initRigidBody(RigidBody& b, NodeState& nd, const AlignedVector<double>& m) {
  const RigidBodySpec& s = b.spec;
  const std::string where = "rigid body '" + s.name + "': ";
  const auto in_range = [&](std::int32_t n) { return n >= 0 && static_cast<std::size_t>(n) < nd.count; };
  if (!in_range(s.reference_node))
    throw std::invalid_argument(where + "reference node " + std::to_string(s.reference_node) + " is not a node");
  if (s.members.empty()) throw std::invalid_argument(where + "no member nodes");
  std::unordered_set<std::int32_t> seen{s.reference_node};
  for (std::int32_t n : s.members) {
    if (!in_range(n)) throw std::invalid_argument(where + "member " + std::to_string(n) + " is not a node");
    if (!seen.insert(n).second)
      throw std::invalid_argument(where + "node " + std::to_string(n) + " is listed twice (or is the reference node)");
  }
  const std::int32_t r = s.reference_node;
  // Centre of mass of the members, then with the reference node's own mass (which
  // moves with the reference node when it is placed at the centre).
  double member_mass = 0.0, extent = 0.0;
  Vec3 first{};
  for (std::int32_t n : s.members) {
    member_mass += m[n];
    first[0] += m[n] * nd.x[n], first[1] += m[n] * nd.y[n], first[2] += m[n] * nd.z[n];
    extent = std::max(extent, std::hypot(nd.x[n] - nd.x[r], nd.y[n] - nd.y[r], nd.z[n] - nd.z[r]));
  }
  const double mass = member_mass + m[r];
  if (!(mass > 0.0)) throw std::invalid_argument(where + "total mass is zero");
  const Vec3 xr{nd.x[r], nd.y[r], nd.z[r]};
  Vec3 com{};
  for (int a = 0; a < 3; ++a)
    com[a] = s.place_reference_at_centre_of_mass && member_mass > 0.0 ? first[a] / member_mass
                                                                      : (first[a] + m[r] * xr[a]) / mass;
  const Vec3 off{com[0] - nd.x[r], com[1] - nd.y[r], com[2] - nd.z[r]};
  const double dist = std::sqrt(dot(off, off));
  if (s.place_reference_at_centre_of_mass) {
    nd.x[r] = nd.x0[r] = com[0];
    nd.y[r] = nd.y0[r] = com[1];
    nd.z[r] = nd.z0[r] = com[2];
  } else if (dist > 1e-9 * std::max(extent, 1e-300)) {
    throw std::invalid_argument(where + "reference node " + std::to_string(r) + " is " + num(dist) +
                                " m from the centre of mass (" + num(com[0]) + ", " +
                                num(com[1]) + ", " + num(com[2]) +
                                "); place it there or set place_reference_at_centre_of_mass");
  }
  b.mass = mass;
  const auto& e = s.extra_inertia;
  b.extra_inertia_body = {e[0], e[3], e[5], e[3], e[1], e[4], e[5], e[4], e[2]};
  b.inertia_body = b.extra_inertia_body;
  b.rx.clear(), b.ry.clear(), b.rz.clear();
  for (std::int32_t n : s.members) {
    const Vec3 d{nd.x[n] - nd.x[r], nd.y[n] - nd.y[r], nd.z[n] - nd.z[r]};
    b.rx.push_back(d[0]), b.ry.push_back(d[1]), b.rz.push_back(d[2]);
    const double d2 = dot(d, d);
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) b.inertia_body[3 * i + j] += m[n] * ((i == j ? d2 : 0.0) - d[i] * d[j]);
  }
  b.orientation = {1, 0, 0, 0, 1, 0, 0, 0, 1};
  b.omega = s.initial_angular_velocity;
  b.angular_momentum = mul(b.inertia_body, b.omega);
  nd.vx[r] = s.initial_velocity[0], nd.vy[r] = s.initial_velocity[1], nd.vz[r] = s.initial_velocity[2];
  for (std::size_t k = 0; k < s.members.size(); ++k) {
    const Vec3 w = cross(b.omega, {b.rx[k], b.ry[k], b.rz[k]});
    const std::int32_t n = s.members[k];
    nd.vx[n] = s.initial_velocity[0] + w[0];
    nd.vy[n] = s.initial_velocity[1] + w[1];
    nd.vz[n] = s.initial_velocity[2] + w[2];
  }
  b.reaction_work = 0.0;
}

void updateRigidBodyMass(RigidBody& b, const AlignedVector<double>& m) {
  const RigidBodySpec& s = b.spec;
  double mass = m[s.reference_node], extent = 0.0;
  Vec3 first{};
  Mat3 inertia = b.extra_inertia_body;
  for (std::size_t k = 0; k < s.members.size(); ++k) {
    const double mk = m[s.members[k]];
    const Vec3 d{b.rx[k], b.ry[k], b.rz[k]};
    mass += mk;
    for (int a = 0; a < 3; ++a) first[a] += mk * d[a];
    extent = std::max(extent, std::sqrt(dot(d, d)));
    const double d2 = dot(d, d);
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) inertia[3 * i + j] += mk * ((i == j ? d2 : 0.0) - d[i] * d[j]);
  }
  const double dist = std::sqrt(dot(first, first)) / mass;
  if (dist > 1e-9 * extent)
    throw std::invalid_argument("rigid body '" + s.name + "': the new masses move its centre of mass " +
                                num(dist) + " m from the reference node; scale its nodes uniformly");
  b.mass = mass;
  b.inertia_body = inertia;
  const Mat3 global = mul(mul(b.orientation, b.inertia_body), transpose(b.orientation));
  b.angular_momentum = mul(global, b.omega);
}

void advanceRigidBody(RigidBody& b, NodeState& nd, const AlignedVector<double>& m, double dt_avg, double dt_next) {
  const RigidBodySpec& s = b.spec;
  const std::int32_t r = s.reference_node;
  const Vec3 xr{nd.x[r], nd.y[r], nd.z[r]};
  Vec3 f{nd.fx[r], nd.fy[r], nd.fz[r]}, mom{};
  for (std::int32_t n : s.members) {
    const Vec3 fn{nd.fx[n], nd.fy[n], nd.fz[n]};
    const Vec3 mn = cross({nd.x[n] - xr[0], nd.y[n] - xr[1], nd.z[n] - xr[2]}, fn);
    for (int a = 0; a < 3; ++a) f[a] += fn[a], mom[a] += mn[a];
  }
  b.force = f, b.moment = mom;

  // Translation of the reference node.
  const Vec3 v_old{nd.vx[r], nd.vy[r], nd.vz[r]};
  Vec3 v_new{};
  for (int a = 0; a < 3; ++a) {
    switch (s.translation[a]) {
      case DofMode::kFree: v_new[a] = v_old[a] + dt_avg * f[a] / b.mass; break;
      case DofMode::kFixed: v_new[a] = 0.0; break;
      case DofMode::kPrescribed: v_new[a] = s.velocity[a]; break;
    }
    b.reaction_force[a] = b.mass * (v_new[a] - v_old[a]) / dt_avg - f[a];
  }

  // Rotation: L += dt M; free components of w from I w = L, the others given, with
  // the inertia at the mid-step orientation exp(w dt/2) Q_n (fixed-point iteration:
  // second order, no energy drift of first order in dt).
  Vec3 l_free = b.angular_momentum;
  for (int a = 0; a < 3; ++a) l_free[a] += dt_avg * mom[a];
  Vec3 w_new = b.omega;
  Mat3 inertia{};
  for (int it = 0; it < 4; ++it) {
    const Mat3 q_mid =
        mul(rotation({0.5 * dt_next * w_new[0], 0.5 * dt_next * w_new[1], 0.5 * dt_next * w_new[2]}), b.orientation);
    inertia = mul(mul(q_mid, b.inertia_body), transpose(q_mid));
    Mat3 sys = inertia;
    Vec3 rhs = l_free;
    for (int a = 0; a < 3; ++a) {
      if (s.rotation[a] == DofMode::kFree) continue;
      for (int j = 0; j < 3; ++j) sys[3 * a + j] = a == j ? 1.0 : 0.0;
      rhs[a] = s.rotation[a] == DofMode::kFixed ? 0.0 : s.angular_velocity[a];
    }
    if (!solve3(sys, rhs, w_new))
      throw std::runtime_error("rigid body '" + s.name +
                               "': the inertia about its free rotation axes is singular (nodes on a line?)");
    for (int a = 0; a < 3; ++a)
      if (s.rotation[a] != DofMode::kFree) w_new[a] = rhs[a];  // exact, not via the solve
  }
  const Vec3 l_new = mul(inertia, w_new);
  const Vec3 w_old = b.omega;
  for (int a = 0; a < 3; ++a) b.reaction_moment[a] = (l_new[a] - l_free[a]) / dt_avg;
  b.reaction_work += (dot(b.reaction_force, {0.5 * (v_old[0] + v_new[0]), 0.5 * (v_old[1] + v_new[1]),
                                             0.5 * (v_old[2] + v_new[2])}) +
                      dot(b.reaction_moment, {0.5 * (w_old[0] + w_new[0]), 0.5 * (w_old[1] + w_new[1]),
                                              0.5 * (w_old[2] + w_new[2])})) *
                     dt_avg;
  const Vec3 w_mid{0.5 * (w_old[0] + w_new[0]), 0.5 * (w_old[1] + w_new[1]), 0.5 * (w_old[2] + w_new[2])};
  const Mat3 extra = mul(mul(b.orientation, b.extra_inertia_body), transpose(b.orientation));
  b.extra_kinetic = 0.5 * dot(w_mid, mul(extra, w_mid));
  b.omega = w_new;
  b.angular_momentum = l_new;
  b.orientation = mul(rotation({w_new[0] * dt_next, w_new[1] * dt_next, w_new[2] * dt_next}), b.orientation);

  // Condition the nodal forces so that the node update lands on the rigid positions.
  const auto drive = [&](std::int32_t n, const Vec3& target) {
    const Vec3 want{(target[0] - nd.x[n]) / dt_next, (target[1] - nd.y[n]) / dt_next,
                    (target[2] - nd.z[n]) / dt_next};
    double* v[3] = {&nd.vx[n], &nd.vy[n], &nd.vz[n]};
    double* fn[3] = {&nd.fx[n], &nd.fy[n], &nd.fz[n]};
    for (int a = 0; a < 3; ++a) {
      if (m[n] > 0.0) {
        *fn[a] = m[n] * (want[a] - *v[a]) / dt_avg;
      } else {
        *v[a] = want[a];
        *fn[a] = 0.0;
      }
    }
  };
  const Vec3 xr_new{xr[0] + dt_next * v_new[0], xr[1] + dt_next * v_new[1], xr[2] + dt_next * v_new[2]};
  drive(r, xr_new);
  for (std::size_t k = 0; k < s.members.size(); ++k) {
    const Vec3 d = mul(b.orientation, Vec3{b.rx[k], b.ry[k], b.rz[k]});
    drive(s.members[k], {xr_new[0] + d[0], xr_new[1] + d[1], xr_new[2] + d[2]});
  }
}

}  // namespace rw
