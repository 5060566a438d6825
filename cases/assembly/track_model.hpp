// TrackModel: one case assembled for the solver (cases/README.md "Model"): the mesh,
// the Domain built from it and the wheel/rail ContactInterface, with the ids the run
// driver and the probes need. Owning; the Domain lives behind a pointer because the
// contact borrows it (a TrackModel may move, the Domain does not).
//  - Element blocks = the mesh's material blocks, in mesh order: rail steel (J2), weld
//    metal (rail steel, yield x weld.yield_ratio), wheel steel (J2), slab concrete
//    (elastic). Block b holds mesh elements [mesh.blocks[b].begin, end).
//  - Nodes 0..mesh_nodes-1 are the mesh's; then the hub reference node (wheel centre,
//    the axle's point mass) and the load-mass node (load_mass_kg, 1 m above it).
//  - Rigid hub: the hub_bore nodes with the reference node at their centre of mass,
//    balanced onto the axle axis by two small point masses on bore nodes; y translation
//    and x, z rotations fixed; x translation and the spin are set by the run driver.
//  - Primary suspension: spring + dashpot along z from the load node (a) to the hub
//    node (b) with preload +load_mass g on the load node; x and y of the load node are
//    a velocity constraint (the driver sets its x velocity).
//  - Fasteners: per pad spring k w along z (damping c w), k_lat w along y and x
//    (damping c k_lat / k w); slab bottom fixed, or Winkler springs (z) held in x, y;
//    absorbing dashpots rho c_p A (normal) and rho c_s A (tangential) to the ground at
//    the rail and slab ends when rail.absorbing_ends; gravity -z on every mass.
// Built ready to step (finalized, penetration scanned) in the settling configuration:
// hub x and spin fixed, suspension spring and dashpot off (its preload carries the load).
#pragma once

#include "cases/config/case_config.hpp"
#include "kernels/contact/contact_interface.hpp"
#include "kernels/domain.hpp"
#include "mesh/track_model_mesh.hpp"

#include <array>
#include <cstddef>
#include <cstdint>
#include <memory>

namespace rw {

struct TrackModel {
  mesh::TrackModelMesh mesh;
  std::unique_ptr<Domain> domain;
  std::unique_ptr<ContactInterface> contact;  // surface a = wheel tread, b = rail top
  PenetrationReport initial_penetration;

  std::int32_t mesh_nodes = 0;
  std::int32_t hub_node = -1;   // rigid hub reference node
  std::int32_t load_node = -1;  // sprung load mass
  std::size_t hub_body = 0;             // index in domain->rigid_bodies
  std::size_t suspension_spring = 0;    // index in domain->springs
  std::size_t load_constraint = 0;      // index in domain->constraints (x, y of the load node)
  double suspension_stiffness = 0.0;    // [N/m], restored after settling
  double suspension_damping = 0.0;      // [N s/m]

  double wheel_mass_kg = 0.0;  // meshed wheel (physical)
  double axle_mass_kg = 0.0;   // lumped on the hub node
  double load_mass_kg = 0.0;
  double gravity = 0.0;        // [m/s^2]
  double unsprung_mass_kg() const { return wheel_mass_kg + axle_mass_kg; }
  double static_load_N() const { return (load_mass_kg + unsprung_mass_kg()) * gravity; }

  std::array<double, 3> wheel_centre{};  // mesh wheel centre (axle point in the rolling-circle plane) [m]
  double rolling_radius = 0.0;           // [m]
  double hub_balancing_mass_kg = 0.0;    // point masses that put the hub's centre of mass on the axle axis
  double hub_eccentricity_m = 0.0;       // x-z distance of the hub centre of mass from the wheel axis
};

// Throws rw::mesh::MeshError (mesh problems) or std::invalid_argument (assembly).
TrackModel assemble_track_model(const CaseConfig& c);
// The same from the case's mesh built beforehand (mesh::build_track_model_mesh of
// track_model_params(c)), so the caller can check it before the Domain is allocated.
TrackModel assemble_track_model(const CaseConfig& c, mesh::TrackModelMesh mesh);

// Mesh element id of element `e` of block `b`.
inline std::int32_t mesh_element(const TrackModel& m, std::size_t b, std::size_t e) {
  return m.mesh.blocks[b].begin + static_cast<std::int32_t>(e);
}

}  // namespace rw
