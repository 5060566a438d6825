// RigidBody: a node set moving rigidly with a reference node, integrated in 3D
// (translation of the reference node; rotation by conservation of the global angular
// momentum, L += dt M, i.e. Euler's equations, with the inertia at the mid-step
// orientation and an incremental (Rodrigues) update of the orientation),
// with each translation and rotation DOF (global axes) free, fixed or given a
// prescribed velocity. The reference node is the body's centre of mass (checked, or
// placed there on request); its own NodeState mass and point masses count in the
// body mass. Spring ends and loads may act on it. Owning its state; the member nodes
// live in NodeState, and advanceRigidBody conditions their forces so that the common
// central-difference update puts them exactly at their rigid positions.
#pragma once

#include "kernels/aligned_vector.hpp"
#include "kernels/node_state.hpp"

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace rw {

enum class DofMode { kFree, kFixed, kPrescribed };

using Vec3 = std::array<double, 3>;
using Mat3 = std::array<double, 9>;  // row-major

struct RigidBodySpec {
  std::string name;
  std::int32_t reference_node = -1;
  std::vector<std::int32_t> members;  // nodes moving with the body (the reference node excluded)
  // Lumped rotational inertia about the reference node, global axes at finalize
  // [kg m^2]: xx, yy, zz, xy, yz, zx (e.g. an axle). Lumped mass: a PointMass on the reference node.
  std::array<double, 6> extra_inertia{};
  // Read every step (the driver may change them between steps).
  std::array<DofMode, 3> translation{DofMode::kFree, DofMode::kFree, DofMode::kFree};
  Vec3 velocity{};  // prescribed translation velocity [m/s] where translation is kPrescribed
  std::array<DofMode, 3> rotation{DofMode::kFree, DofMode::kFree, DofMode::kFree};  // about global x, y, z
  Vec3 angular_velocity{};  // prescribed [rad/s] where rotation is kPrescribed
  // Initial motion, applied to the reference and member nodes by Domain::finalize.
  Vec3 initial_velocity{};
  Vec3 initial_angular_velocity{};
  // Move the reference node to the members' centre of mass (its own mass moves with it);
  // else it must already be at the centre of mass (1e-9 of the body size).
  bool place_reference_at_centre_of_mass = false;
};

struct RigidBody {
  RigidBodySpec spec;
  double mass = 0.0;         // inertial mass, reference node included [kg]
  Mat3 inertia_body{};       // about the reference node, body frame (= global at finalize) [kg m^2]
  Mat3 extra_inertia_body{}; // the lumped part of inertia_body
  Mat3 orientation{1, 0, 0, 0, 1, 0, 0, 0, 1};  // body frame -> global at t_n
  Vec3 omega{};              // angular velocity at t_{n-1/2}, global [rad/s]
  Vec3 angular_momentum{};   // about the reference node at t_{n-1/2}, global [kg m^2/s]
  std::vector<double> rx, ry, rz;  // member offsets from the reference node, body frame [m]
  // Results of the last advance (t_n).
  Vec3 force{}, moment{};                    // resultant of the applied nodal forces [N], [N m]
  Vec3 reaction_force{}, reaction_moment{};  // supplied by the fixed / prescribed DOFs [N], [N m]
  double reaction_work = 0.0;                // cumulative work of the reactions [J]
  double extra_kinetic = 0.0;                // 1/2 w.I_extra w at t_n [J]
};

// Mass properties and member offsets from the current positions and inertial masses;
// sets the initial velocities. Throws std::invalid_argument (bad node, duplicate,
// reference not at the centre of mass, zero mass).
void initRigidBody(RigidBody& b, NodeState& nodes, const AlignedVector<double>& inertial_mass);

// Recomputes mass and body-frame inertia from the member offsets and new inertial
// masses (mass scaling), keeping the angular velocity. Throws std::invalid_argument
// when the centre of mass would leave the reference node.
void updateRigidBodyMass(RigidBody& b, const AlignedVector<double>& inertial_mass);

// One step: resultant of nodes' forces at t_n, new velocity and angular velocity
// (t_{n+1/2}, DOF modes applied), orientation at t_{n+1}; rewrites the forces of the
// reference and member nodes to the values that move them rigidly in the node update
// (v += dt_avg f/m, x += dt_next v). Throws std::runtime_error when the free rotation
// DOFs have a singular inertia block.
void advanceRigidBody(RigidBody& b, NodeState& nodes, const AlignedVector<double>& inertial_mass, double dt_avg,
                      double dt_next);

}  // namespace rw
