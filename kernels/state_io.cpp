#include "kernels/state_io.hpp"

#include "kernels/checksum.hpp"

#include <cstddef>
#include <span>
#include <stdexcept>
#include <string>

namespace rw {

namespace {

template <class T, class A>
std::uint32_t crcOf(const std::vector<T, A>& v, std::size_t n, std::uint32_t crc) {
  return crc32(std::as_bytes(std::span<const T>(v.data(), n)), crc);
}

template <class Io>
void visitLedger(Io& io, EnergyLedger& l) {
  for (double* v : {&l.time, &l.kinetic, &l.internal, &l.plastic, &l.hourglass, &l.bulk_viscosity, &l.spring,
                    &l.damping, &l.contributor_stored, &l.contributor_dissipated, &l.gravity_work, &l.load_work,
                    &l.reaction_work, &l.external_work, &l.system, &l.residual, &l.reference, &l.relative_residual})
    io.value(*v);
}

void checkDofModes(const std::array<DofMode, 3>& m, const std::string& body) {
  for (DofMode d : m)
    if (d != DofMode::kFree && d != DofMode::kFixed && d != DofMode::kPrescribed)
      throw StateFormatError("snapshot: rigid body '" + body + "' has DOF mode " + std::to_string(int(d)) +
                             ", expected 0, 1 or 2");
}

}  // namespace

std::uint32_t modelFingerprint(const Domain& d) {
  const NodeState& n = d.nodes;
  const std::uint64_t count = n.count;
  std::uint32_t c = crc32(std::as_bytes(std::span<const std::uint64_t>(&count, 1)));
  for (const auto* a : {&n.x0, &n.y0, &n.z0, &n.mass}) c = crcOf(*a, n.count, c);
  for (const HexBlock& b : d.blocks)
    for (const auto& corner : b.conn) c = crcOf(corner, b.padded, c);
  c = crcOf(d.springs.node_a, d.springs.size(), c);
  c = crcOf(d.springs.node_b, d.springs.size(), c);
  return c;
}

// One list of the state for both directions (ByteWriter or ByteReader).
template <class Io>
void visitState(Io& io, Domain& d) {
  if (!d.finalized_) throw std::logic_error("domain state: the domain is not finalized");
  if (d.failed_) throw std::logic_error("domain state: the domain's last step failed (build a new one)");
  io.tag("RWDM");
  io.count(kDomainStateVersion, "domain state version");
  io.count(d.nodes.count, "node count");
  io.count(d.blocks.size(), "element block count");
  for (const HexBlock& b : d.blocks) io.count(b.count, "elements of block '" + b.name + "'");
  io.count(d.springs.size(), "spring count");
  io.count(d.rigid_bodies.size(), "rigid body count");
  io.count(d.constraints.size(), "velocity constraint count");
  io.count(d.loads.size(), "nodal load count");
  io.count(d.contributors_.size(), "force contributor count");
  io.count(modelFingerprint(d), "model fingerprint (reference positions, masses, connectivity, springs)");

  io.tag("TIME");
  io.value(d.t_);
  io.value(d.dt_prev_);
  io.value(d.cycle_);
  io.value(d.time_step.safety);
  io.value(d.time_step.fixed_dt);
  io.value(d.time_step.max_dt);
  io.values(d.gravity);
  io.value(d.mass_damping);

  io.tag("NODE");
  NodeState& n = d.nodes;
  io.fixed(n.x, "node x"), io.fixed(n.y, "node y"), io.fixed(n.z, "node z");
  io.fixed(n.vx, "node vx"), io.fixed(n.vy, "node vy"), io.fixed(n.vz, "node vz");
  io.fixed(n.fx, "node fx"), io.fixed(n.fy, "node fy"), io.fixed(n.fz, "node fz");
  io.fixed(d.scale_, "mass scale");
  io.fixed(d.inertial_mass_, "inertial mass");
  io.fixed(d.inv_mass_, "inverse inertial mass");
  io.value(d.spring_dt_min_);
  io.value(d.spring_dt_id_);

  for (HexBlock& b : d.blocks) {
    io.tag("BLCK");
    const std::string w = "block '" + b.name + "' ";
    for (auto [a, name] : {std::pair{&b.sxx, "sxx"}, {&b.syy, "syy"}, {&b.szz, "szz"}, {&b.sxy, "sxy"},
                           {&b.syz, "syz"}, {&b.szx, "szx"}, {&b.eps_p, "plastic strain"},
                           {&b.plastic_work, "plastic work"}, {&b.volume, "volume"}, {&b.dt_factor, "dt factor"}})
      io.fixed(*a, w + name);
    for (auto& q : b.hg) io.fixed(q, w + "hourglass force");
  }

  io.tag("RIGD");
  for (RigidBody& r : d.rigid_bodies) {
    io.count(r.spec.members.size(), "members of rigid body '" + r.spec.name + "'");
    io.value(r.mass);
    for (auto* m : {&r.inertia_body, &r.extra_inertia_body, &r.orientation}) io.values(*m);
    for (auto* v : {&r.omega, &r.angular_momentum, &r.force, &r.moment, &r.reaction_force, &r.reaction_moment})
      io.values(*v);
    io.value(r.reaction_work);
    io.value(r.extra_kinetic);
    io.fixed(r.rx, "rigid body offsets x"), io.fixed(r.ry, "rigid body offsets y"), io.fixed(r.rz, "rigid body offsets z");
    io.values(r.spec.translation), io.values(r.spec.velocity);
    io.values(r.spec.rotation), io.values(r.spec.angular_velocity);
    if constexpr (Io::kReading) checkDofModes(r.spec.translation, r.spec.name), checkDofModes(r.spec.rotation, r.spec.name);
  }

  io.tag("BNDC");
  for (VelocityConstraint& c : d.constraints) {
    io.count(c.nodes.size(), "nodes of velocity constraint '" + c.name + "'");
    io.values(c.dof);
    io.values(c.velocity);
  }
  for (std::size_t k = 0; k < d.loads.size(); ++k) {
    io.values(d.loads[k].force);
    io.values(d.load_history_[k].force);
    io.values(d.load_history_[k].pos);
  }

  io.tag("ENRG");
  visitLedger(io, d.ledger_);
  visitLedger(io, d.ledger0_);
  io.value(d.have_ledger0_);
  io.value(d.rigid_reaction_work_);
  io.tag("END.");
}

void writeDomainState(const Domain& d, ByteWriter& out) {
  visitState(out, const_cast<Domain&>(d));  // the writer only reads
}

void readDomainState(Domain& d, ByteReader& in) {
  visitState(in, d);
}

}  // namespace rw
