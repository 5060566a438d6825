#include "cases/assembly/track_model.hpp"

#include "cases/assembly/hex_faces.hpp"
#include "cases/assembly/track_model_params.hpp"
#include "kernels/hex_geometry.hpp"
#include "mesh/build_track_model.hpp"
#include "mesh/mesh_summary.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace rw {

namespace {

Material steel(const std::string& name, const SteelConfig& s, double yield_scale) {
  Material m;
  m.name = name;
  m.model = MaterialModel::kJ2;
  m.density = s.density_kg_per_m3;
  m.youngs_modulus = s.E_Pa;
  m.poisson = s.poisson;
  m.yield_stress = s.yield_Pa * yield_scale;
  switch (s.hardening) {
    case HardeningLaw::kBilinear: m.tangent_modulus = s.tangent_modulus_Pa; break;
    case HardeningLaw::kNone: m.tangent_modulus = 0.0; break;
    case HardeningLaw::kTable:
      m.hardening = Hardening::kTable;
      for (const FlowPoint& p : s.hardening_table) {
        m.table_plastic_strain.push_back(p.plastic_strain);
        m.table_flow_stress.push_back(p.flow_stress_Pa * yield_scale);
      }
      break;
  }
  return m;
}

Material concrete(const SlabConfig& s) {
  Material m;
  m.name = "slab_concrete";
  m.model = MaterialModel::kElastic;
  m.density = s.density_kg_per_m3;
  m.youngs_modulus = s.E_Pa;
  m.poisson = s.poisson;
  return m;
}

Material block_material(const CaseConfig& c, mesh::Index material) {
  switch (material) {
    case mesh::kRailSteel: return steel("rail_steel", c.materials.rail, 1.0);
    case mesh::kWeldMetal: return steel("weld_metal", c.materials.rail, c.weld.yield_ratio);
    case mesh::kWheelSteel: return steel("wheel_steel", c.materials.wheel, 1.0);
    case mesh::kSlabConcrete: break;
  }
  return concrete(c.slab);
}

const mesh::Surface& surface(const mesh::TrackModelMesh& m, const std::string& name) {
  const auto it = m.surfaces.find(name);
  if (it == m.surfaces.end()) throw std::invalid_argument("mesh has no surface '" + name + "'");
  return it->second;
}

const std::vector<mesh::Index>& node_set(const mesh::TrackModelMesh& m, const std::string& name) {
  const auto it = m.node_sets.find(name);
  if (it == m.node_sets.end() || it->second.empty()) throw std::invalid_argument("mesh has no node set '" + name + "'");
  return it->second;
}

// Viscous boundary (Lysmer-Kuhlemeyer) on a surface normal to x: dashpots to the
// ground, rho c_p A along x, rho c_s A along y and z.
void add_absorbing_end(Domain& d, const mesh::TrackModelMesh& m, const std::string& name, const Material& mat) {
  const ElasticConstants e = elasticConstants(mat);
  const double cp = std::sqrt(e.plane_wave_modulus / mat.density), cs = std::sqrt(e.mu / mat.density);
  for (const auto& [node, area] : node_tributary_areas(m, surface(m, name)))
    d.springs.add(node, kGround, 0, 0, 0, mat.density * cp * area, mat.density * cs * area, mat.density * cs * area);
}

// Balancing masses for the rigid hub (like a wheel balance): the lumped masses of the
// hub bore nodes follow the graded circumferential cells, so their centre of mass lies
// some 10-20 um off the axle; the hub turns about its centre of mass, and an eccentric
// axle would make the tread run out by as much. Two point masses on the bore nodes that
// bracket the direction opposite the imbalance bring the centre of mass onto the axis
// (x, z of `axis`). Returns the point masses (none when balanced).
std::vector<PointMass> hub_balancing_masses(const Domain& d, const HexBlock& wheel, const std::vector<mesh::Index>& bore,
                                            const std::array<double, 3>& axis) {
  std::vector<double> mass(d.nodes.count, 0.0);
  for (std::size_t e = 0; e < wheel.count; ++e) {
    double x[8], y[8], z[8];
    for (int k = 0; k < 8; ++k) {
      const std::int32_t n = wheel.conn[k][e];
      x[k] = d.nodes.x[n], y[k] = d.nodes.y[n], z[k] = d.nodes.z[n];
    }
    const double v = hex::volume(x, y, z);
    for (int k = 0; k < 8; ++k) mass[wheel.conn[k][e]] += wheel.material.density * v / 8;
  }
  double sx = 0, sz = 0, total = 0;
  for (mesh::Index n : bore) {
    sx += mass[n] * (d.nodes.x[n] - axis[0]);
    sz += mass[n] * (d.nodes.z[n] - axis[2]);
    total += mass[n];
  }
  if (std::hypot(sx, sz) <= 1e-12 * total) return {};
  // Bore node angles about the axis; the pair around the target angle -S.
  const double target = std::atan2(-sz, -sx);
  mesh::Index below = -1, above = -1;
  double best_below = -1e9, best_above = 1e9;
  for (mesh::Index n : bore) {
    const double rel = std::remainder(std::atan2(d.nodes.z[n] - axis[2], d.nodes.x[n] - axis[0]) - target, 2 * std::numbers::pi);
    if (rel <= 0 && rel > best_below) best_below = rel, below = n;
    if (rel > 0 && rel < best_above) best_above = rel, above = n;
  }
  // Solve m_b r_b + m_a r_a = -S for the two masses (both >= 0: the pair brackets -S).
  const double bx = d.nodes.x[below] - axis[0], bz = d.nodes.z[below] - axis[2];
  const double ax = d.nodes.x[above] - axis[0], az = d.nodes.z[above] - axis[2];
  const double det = bx * az - bz * ax;
  const double mb = (-sx * az + sz * ax) / det, ma = (bx * -sz - bz * -sx) / det;
  std::vector<PointMass> out;
  if (mb > 0) out.push_back({below, mb});
  if (ma > 0) out.push_back({above, ma});
  return out;
}

}  // namespace

TrackModel assemble_track_model(const CaseConfig& c) {
  return assemble_track_model(c, mesh::build_track_model_mesh(track_model_params(c)));
}

TrackModel assemble_track_model(const CaseConfig& c, mesh::TrackModelMesh mesh) {
  TrackModel tm;
  tm.mesh = std::move(mesh);
  const mesh::TrackModelMesh& m = tm.mesh;
  tm.domain = std::make_unique<Domain>();
  Domain& d = *tm.domain;

  tm.mesh_nodes = static_cast<std::int32_t>(m.node_count());
  tm.hub_node = tm.mesh_nodes;
  tm.load_node = tm.mesh_nodes + 1;
  d.nodes.resize(m.node_count() + 2);
  for (std::size_t i = 0; i < m.node_count(); ++i) {
    d.nodes.x[i] = d.nodes.x0[i] = m.x[i];
    d.nodes.y[i] = d.nodes.y0[i] = m.y[i];
    d.nodes.z[i] = d.nodes.z0[i] = m.z[i];
  }
  tm.wheel_centre = m.wheel.centre;
  tm.rolling_radius = m.wheel.rolling_radius;
  const auto place = [&](std::int32_t n, double dz) {
    d.nodes.x[n] = d.nodes.x0[n] = tm.wheel_centre[0];
    d.nodes.y[n] = d.nodes.y0[n] = tm.wheel_centre[1];
    d.nodes.z[n] = d.nodes.z0[n] = tm.wheel_centre[2] + dz;
  };
  place(tm.hub_node, 0.0);
  place(tm.load_node, 1.0);

  // Element blocks, one per material.
  HourglassControl hourglass;
  hourglass.form = c.solver.hourglass_form == HourglassType::kViscous ? HourglassForm::kViscous : HourglassForm::kStiffness;
  hourglass.coefficient = c.solver.hourglass_coefficient;
  const BulkViscosity bulk{c.solver.bulk_viscosity_linear, c.solver.bulk_viscosity_quadratic};
  for (const mesh::ElementBlock& b : m.blocks) {
    std::vector<std::array<std::int32_t, 8>> conn(static_cast<std::size_t>(b.end - b.begin));
    for (std::size_t e = 0; e < conn.size(); ++e)
      for (int k = 0; k < 8; ++k) conn[e][k] = m.hex[8 * (static_cast<std::size_t>(b.begin) + e) + k];
    d.blocks.push_back(makeHexBlock(m.material_names.at(static_cast<std::size_t>(b.material)),
                                    block_material(c, b.material), hourglass, bulk, conn, d.nodes.count));
  }

  // Masses: the meshed wheel, the axle share, the load.
  tm.wheel_mass_kg = mesh::part_volumes(m)[mesh::kPartWheel] * c.materials.wheel.density_kg_per_m3;
  tm.axle_mass_kg = c.vehicle.axle_mass_kg;
  if (c.vehicle.preset == VehiclePreset::kCrh380a) {
    tm.axle_mass_kg = kCrh380aUnsprungMassKg - tm.wheel_mass_kg;
    if (tm.axle_mass_kg < 0)
      throw std::invalid_argument("vehicle.preset = \"crh380a\": the meshed wheel weighs " +
                                  std::to_string(tm.wheel_mass_kg) + " kg, more than the preset's " +
                                  std::to_string(kCrh380aUnsprungMassKg) + " kg unsprung mass");
  }
  tm.load_mass_kg = c.vehicle.load_mass_kg;
  tm.gravity = c.vehicle.gravity_m_per_s2;
  if (tm.axle_mass_kg > 0) d.point_masses.push_back({tm.hub_node, tm.axle_mass_kg});
  d.point_masses.push_back({tm.load_node, tm.load_mass_kg});
  d.gravity = {0.0, 0.0, -tm.gravity};

  // Rigid hub (settling configuration: only z free).
  RigidBody hub;
  hub.spec.name = "hub";
  hub.spec.reference_node = tm.hub_node;
  for (mesh::Index n : node_set(m, "hub_bore")) hub.spec.members.push_back(n);
  hub.spec.place_reference_at_centre_of_mass = true;
  for (std::size_t b = 0; b < m.blocks.size(); ++b)
    if (m.blocks[b].material == mesh::kWheelSteel)
      for (const PointMass& p : hub_balancing_masses(d, d.blocks[b], node_set(m, "hub_bore"), tm.wheel_centre)) {
        d.point_masses.push_back(p);
        tm.hub_balancing_mass_kg += p.mass;
      }
  hub.spec.translation = {DofMode::kFixed, DofMode::kFixed, DofMode::kFree};
  hub.spec.rotation = {DofMode::kFixed, DofMode::kFixed, DofMode::kFixed};
  tm.hub_body = d.rigid_bodies.size();
  d.rigid_bodies.push_back(hub);

  // Primary suspension: off while settling; its preload holds the load mass and pushes the hub down.
  tm.suspension_stiffness = c.vehicle.suspension_stiffness_N_per_m;
  tm.suspension_damping = c.vehicle.suspension_damping_Ns_per_m;
  tm.suspension_spring = d.springs.add(tm.load_node, tm.hub_node, 0, 0, 0, 0, 0, 0, 0, 0, tm.load_mass_kg * tm.gravity);
  tm.load_constraint = d.constraints.size();
  d.constraints.push_back({"load mass x, y", {tm.load_node}, {true, true, false}, {0, 0, 0}, {}});

  // Fasteners.
  const FastenerConfig& f = c.fasteners;
  const double lateral_damping = f.damping_Ns_per_m * f.lateral_stiffness_N_per_m / f.stiffness_N_per_m;
  for (const mesh::Fastener& fa : m.fasteners)
    for (const mesh::PadSpring& p : fa.springs)
      d.springs.add(p.rail_node, p.slab_node, f.lateral_stiffness_N_per_m * p.weight,
                    f.lateral_stiffness_N_per_m * p.weight, f.stiffness_N_per_m * p.weight, lateral_damping * p.weight,
                    lateral_damping * p.weight, f.damping_Ns_per_m * p.weight);

  // Slab bottom.
  const std::vector<mesh::Index>& bottom = node_set(m, "slab_bottom");
  if (c.slab.bottom == SlabBottom::kFixed) {
    d.constraints.push_back({"slab bottom", {bottom.begin(), bottom.end()}, {true, true, true}, {0, 0, 0}, {}});
  } else {
    for (const auto& [node, area] : node_tributary_areas(m, surface(m, "slab_bottom")))
      d.springs.add(node, kGround, 0, 0, c.slab.foundation_stiffness_Pa_per_m * area, 0, 0, 0);
    d.constraints.push_back({"slab bottom x, y", {bottom.begin(), bottom.end()}, {true, true, false}, {0, 0, 0}, {}});
  }

  if (c.rail.absorbing_ends) {
    const Material rail = block_material(c, mesh::kRailSteel), slab = block_material(c, mesh::kSlabConcrete);
    for (const char* end : {"rail_end_min_x", "rail_end_max_x"}) add_absorbing_end(d, m, end, rail);
    for (const char* end : {"slab_end_min_x", "slab_end_max_x"}) add_absorbing_end(d, m, end, slab);
  }

  d.time_step.safety = c.run.time_step_safety;

  ContactParams cp;
  cp.penalty_factor = c.contact.penalty_factor;
  cp.friction = c.contact.friction;
  const std::vector<HexFace> tread = hex_faces_of_surface(m, surface(m, "wheel_tread"));
  const std::vector<HexFace> top = hex_faces_of_surface(m, surface(m, "rail_top"));
  tm.contact = std::make_unique<ContactInterface>(d, contactSurfaceFromHexFaces("wheel tread", d.blocks, d.nodes, tread),
                                                  contactSurfaceFromHexFaces("rail top", d.blocks, d.nodes, top), cp);
  d.addContributor(tm.contact.get());
  d.finalize();
  tm.initial_penetration = tm.contact->scanPenetration(d.nodes);
  tm.hub_eccentricity_m = std::hypot(d.nodes.x[tm.hub_node] - tm.wheel_centre[0], d.nodes.z[tm.hub_node] - tm.wheel_centre[2]);
  return tm;
}

}  // namespace rw
