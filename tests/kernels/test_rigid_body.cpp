// Rigid bodies. References: conservation of angular momentum about a free axis
// (no applied moment about it) and exact kinematics: a hub spinning about y with
// x, z rotation and y translation fixed, x velocity prescribed, falling freely in
// z under gravity, with an applied moment about x that the fixed DOF must absorb:
// L_y constant (1e-12 relative), the fixed DOFs exactly fixed, z = -g t^2 / 2 and
// the spin angle w t (1e-9); a torque-free asymmetric body keeps its angular
// momentum vector (1e-12) and kinetic energy (1e-5, the chord-velocity error is
// (w dt)^2 ~ 1e-6); a rigid body on a spring from its reference node vibrates
// with the period 2 pi sqrt(M / k) (0.5 %).
#include "kernels/domain.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

namespace rw {
namespace {

// A hub: 2 rings of `per_ring` nodes of radius r at y = +-w/2 around the y axis, 1 kg
// each, and the reference node at the origin (5 kg).
RigidBody hubBody(Domain& d, int per_ring, double r, double w) {
  const int n = 2 * per_ring + 1;
  d.nodes.resize(n);
  RigidBody b;
  b.spec.name = "hub";
  b.spec.reference_node = 0;
  d.point_masses.push_back({0, 5.0});
  for (int side = 0; side < 2; ++side)
    for (int k = 0; k < per_ring; ++k) {
      const int id = 1 + side * per_ring + k;
      const double a = 2 * std::numbers::pi * k / per_ring;
      d.nodes.x[id] = d.nodes.x0[id] = r * std::cos(a);
      d.nodes.z[id] = d.nodes.z0[id] = r * std::sin(a);
      d.nodes.y[id] = d.nodes.y0[id] = side == 0 ? -0.5 * w : 0.5 * w;
      d.point_masses.push_back({id, 1.0});
      b.spec.members.push_back(id);
    }
  return b;
}

TEST(RigidBody, SpinningHubKeepsAngularMomentumAndFixedDofs) {
  Domain d;
  const double r = 0.1, w = 0.1, w0 = 50.0, vx = 10.0, g = 9.81;
  RigidBody hub = hubBody(d, 32, r, w);
  hub.spec.extra_inertia = {0.0, 0.2, 0.0, 0, 0, 0};  // axle
  hub.spec.translation = {DofMode::kPrescribed, DofMode::kFixed, DofMode::kFree};
  hub.spec.velocity = {vx, 0, 0};
  hub.spec.rotation = {DofMode::kFixed, DofMode::kFree, DofMode::kFixed};
  hub.spec.initial_velocity = {vx, 0, 0};
  hub.spec.initial_angular_velocity = {0, w0, 0};
  d.rigid_bodies.push_back(hub);
  // A moment about x: +F z on a node at y = +w/2 and -F z on one at y = -w/2 (x = r).
  const double f = 100.0;
  d.loads.push_back({1 + 32, {0, 0, f}, {}});
  d.loads.push_back({1, {0, 0, -f}, {}});
  d.gravity = {0, 0, -g};
  d.time_step.fixed_dt = 1e-4;
  d.finalize();
  const RigidBody& b = d.rigid_bodies[0];
  const double l0 = b.angular_momentum[1];
  EXPECT_NEAR(l0, (64 * r * r + 0.2) * w0, 1e-12 * l0);
  for (int s = 0; s < 2000; ++s) {
    ASSERT_TRUE(d.step().ok());
    ASSERT_EQ(b.omega[0], 0.0);
    ASSERT_EQ(b.omega[2], 0.0);
    ASSERT_EQ(d.nodes.y[0], 0.0);
    ASSERT_EQ(d.nodes.vy[0], 0.0);
    ASSERT_NEAR(b.angular_momentum[1], l0, 1e-12 * l0);
  }
  // Moment about x of the loads, f (w/2) + f (w/2) = f w (from y x z: M_x = y F_z).
  EXPECT_NEAR(b.reaction_moment[0], -f * w, 1e-9 * f * w);
  const double t = d.time();
  EXPECT_NEAR(d.nodes.vx[0], vx, 1e-9 * vx);
  EXPECT_NEAR(d.nodes.x[0], vx * t, 1e-9 * vx * t);
  EXPECT_NEAR(d.nodes.z[0], -0.5 * g * t * t, 1e-9 * g * t * t);
  // Node 1 started at angle 0 in the x-z plane; a rotation +w0 t about y takes
  // (r, 0) to (r cos, -r sin) in (x, z).
  const double th = w0 * t;
  EXPECT_NEAR(d.nodes.x[1] - d.nodes.x[0], r * std::cos(th), 1e-9);
  EXPECT_NEAR(d.nodes.z[1] - d.nodes.z[0], -r * std::sin(th), 1e-9);
  EXPECT_NEAR(d.nodes.y[1], -0.5 * w, 1e-12);
}

TEST(RigidBody, TorqueFreeAsymmetricBodyKeepsMomentumAndEnergy) {
  Domain d;
  d.nodes.resize(9);
  RigidBody b;
  b.spec.name = "brick";
  b.spec.reference_node = 0;
  b.spec.place_reference_at_centre_of_mass = true;
  const double half[3] = {0.3, 0.2, 0.1};
  for (int k = 0; k < 8; ++k) {
    const int id = k + 1;
    d.nodes.x[id] = d.nodes.x0[id] = (k & 1 ? 1 : -1) * half[0];
    d.nodes.y[id] = d.nodes.y0[id] = (k & 2 ? 1 : -1) * half[1];
    d.nodes.z[id] = d.nodes.z0[id] = (k & 4 ? 1 : -1) * half[2];
    d.point_masses.push_back({id, 1.0 + 0.25 * k});
    b.spec.members.push_back(id);
  }
  b.spec.initial_angular_velocity = {1.0, 0.5, 20.0};  // mostly about the axis of largest inertia
  d.rigid_bodies.push_back(b);
  d.time_step.fixed_dt = 1e-4;
  d.finalize();
  const RigidBody& rb = d.rigid_bodies[0];
  const auto l0 = rb.angular_momentum;
  const double ln = std::hypot(l0[0], l0[1], l0[2]);
  ASSERT_TRUE(d.step().ok());
  const double ke0 = d.energy().kinetic;
  for (int s = 0; s < 5000; ++s) ASSERT_TRUE(d.step().ok());
  for (int a = 0; a < 3; ++a) EXPECT_NEAR(rb.angular_momentum[a], l0[a], 1e-12 * ln);
  EXPECT_NEAR(d.energy().kinetic, ke0, 1e-5 * ke0);
  // The spin axis moved in the body (the body is not symmetric): w is not constant.
  EXPECT_GT(std::abs(rb.omega[0] - 1.0) + std::abs(rb.omega[1] - 0.5), 1e-3);
}

TEST(RigidBody, OnASpringFromItsReferenceNode) {
  Domain d;
  RigidBody hub = hubBody(d, 16, 0.1, 0.1);
  hub.spec.translation = {DofMode::kFixed, DofMode::kFixed, DofMode::kFree};
  hub.spec.rotation = {DofMode::kFixed, DofMode::kFixed, DofMode::kFixed};
  d.rigid_bodies.push_back(hub);
  const double k = 1.176e6, mass = 5.0 + 32.0;
  d.springs.add(0, kGround, 0, 0, k, 0, 0, 0);
  d.nodes.z[0] = 0.001;  // reference node displaced: the members follow from the first step
  for (int id = 1; id <= 32; ++id) d.nodes.z[id] += 0.001;
  d.finalize();
  EXPECT_NEAR(d.springCriticalDt(), 2 * std::sqrt(mass / k), 1e-12);
  d.time_step.max_dt = 2 * std::numbers::pi * std::sqrt(mass / k) / 1000;
  std::vector<double> up;  // times of up-crossings of z = 0
  double prev = d.nodes.z[0];
  while (d.time() < 10 * 2 * std::numbers::pi * std::sqrt(mass / k)) {
    const double t0 = d.time();
    ASSERT_TRUE(d.step().ok());
    const double z = d.nodes.z[0];
    if (prev < 0 && z >= 0) up.push_back(t0 + (d.time() - t0) * (-prev) / (z - prev));
    prev = z;
  }
  ASSERT_GE(up.size(), 5u);
  const double period = (up.back() - up.front()) / (up.size() - 1);
  EXPECT_NEAR(period / (2 * std::numbers::pi * std::sqrt(mass / k)), 1.0, 0.005);
  EXPECT_NEAR(d.nodes.z[5] - d.nodes.z[0], 0.1 * std::sin(2 * std::numbers::pi * 4 / 16), 1e-12);
}

TEST(RigidBody, ReferenceNodeWithItsOwnMassPlacedAtTheMembersCentre) {
  // The reference node carries 5 kg and starts 0.05 m off the ring's axis: placed at
  // the centre of mass it must land on the axis (its own mass moves with it), and the
  // body must then accept the physical masses (finalize's mass update checks the centre).
  Domain d;
  RigidBody hub = hubBody(d, 8, 0.1, 0.1);
  d.nodes.x[0] = d.nodes.x0[0] = 0.05;
  d.nodes.z[0] = d.nodes.z0[0] = -0.02;
  hub.spec.place_reference_at_centre_of_mass = true;
  d.rigid_bodies.push_back(hub);
  d.time_step.fixed_dt = 1e-4;
  ASSERT_NO_THROW(d.finalize());
  EXPECT_NEAR(d.nodes.x[0], 0.0, 1e-15);
  EXPECT_NEAR(d.nodes.y[0], 0.0, 1e-15);
  EXPECT_NEAR(d.nodes.z[0], 0.0, 1e-15);
  EXPECT_NEAR(d.rigid_bodies[0].mass, 5.0 + 16.0, 1e-12);
}

TEST(RigidBody, ReferenceNodeAwayFromCentreOfMassIsAnError) {
  Domain d;
  RigidBody hub = hubBody(d, 8, 0.1, 0.1);
  d.nodes.x[0] = d.nodes.x0[0] = 0.01;
  d.rigid_bodies.push_back(hub);
  d.time_step.fixed_dt = 1e-4;
  EXPECT_THROW(d.finalize(), std::invalid_argument);
}

}  // namespace
}  // namespace rw
