#include "kernels/contact/contact_state_io.hpp"

#include "kernels/contact/contact_pass.hpp"

#include <string>

namespace rw {

namespace {

template <class Io>
void visitOutput(Io& io, ContactOutput& o) {
  io.value(o.time);
  for (auto* f : {&o.normal_force, &o.tangential_force})
    for (ContactVec& v : *f) io.values(v);
  io.value(o.area);
  io.value(o.active);
  io.value(o.max_penetration);
  io.value(o.mean_penetration);
  io.value(o.max_penetration_node);
  io.value(o.penalty_energy);
  io.value(o.stick_energy);
  io.value(o.friction_dissipation);
  io.value(o.searches);
  io.value(o.steps_since_search);
  io.value(o.travel);
}

// Result and Pass are ContactInterface's private types: deduced, never named here.
template <class Io, class Result>
void visitResult(Io& io, Result& r) {
  io.value(r.active);
  io.value(r.tri);
  for (double& w : r.w) io.value(w);
  for (double* v : {&r.g, &r.fn, &r.k, &r.dissipated}) io.value(*v);
  for (double& n : r.n) io.value(n);
}

[[noreturn]] void badIndex(const std::string& what, std::int64_t value, std::int64_t limit) {
  throw StateFormatError("snapshot: contact " + what + " " + std::to_string(value) + ", expected in [0, " +
                         std::to_string(limit) + ")");
}

// The candidate lists, near list and results index the surfaces: check them all.
template <class Pass>
void checkPass(const Pass& p) {
  const std::int64_t ns = static_cast<std::int64_t>(p.slave->nodes.size());
  const std::int64_t nf = static_cast<std::int64_t>(p.master->faceCount());
  const auto& off = p.cand.offset;
  if (!off.empty()) {
    if (static_cast<std::int64_t>(off.size()) != ns + 1 || off[0] != 0 ||
        off.back() != static_cast<std::int64_t>(p.cand.face.size()))
      throw StateFormatError("snapshot: contact candidate offsets do not match the slave count " + std::to_string(ns));
    for (std::size_t i = 1; i < off.size(); ++i)
      if (off[i] < off[i - 1]) throw StateFormatError("snapshot: contact candidate offsets decrease");
  }
  for (std::int32_t f : p.cand.face)
    if (f < 0 || f >= nf) badIndex("candidate face", f, nf);
  for (std::size_t j = 0; j < p.near.size(); ++j)
    if (p.near[j] < 0 || p.near[j] >= ns || (j > 0 && p.near[j] <= p.near[j - 1]))
      badIndex("near slave (ascending)", p.near[j], ns);
  for (const auto& r : p.res)
    if (r.active && (r.tri < 0 || r.tri >= 2 * nf)) badIndex("contact triangle", r.tri, 2 * nf);
}

}  // namespace

// One list of the state for both directions (ByteWriter or ByteReader).
template <class Io>
void visitState(Io& io, ContactInterface& c) {
  io.tag("RWCI");
  io.count(kContactStateVersion, "contact state version");
  io.count(c.passes_.size(), "contact directions");
  io.count(c.a_.nodes.size(), "nodes of contact surface '" + c.a_.name + "'");
  io.count(c.b_.nodes.size(), "nodes of contact surface '" + c.b_.name + "'");
  io.count(c.a_.faceCount(), "faces of contact surface '" + c.a_.name + "'");
  io.count(c.b_.faceCount(), "faces of contact surface '" + c.b_.name + "'");
  double radius = c.radius_;
  io.value(radius);
  if (radius != c.radius_)
    throw StateFormatError("snapshot of another contact: search radius " + std::to_string(radius) + " m, the model's " +
                           std::to_string(c.radius_) + " m");
  io.value(c.started_);
  io.value(c.t_last_);
  io.value(c.dt_crit_);
  visitOutput(io, c.out_);
  for (auto& ps : c.passes_) {
    auto& p = *ps;
    io.tag("PASS");
    const std::size_t ns = p.slave->nodes.size();
    io.sized(p.cand.offset, "candidate offsets", ns + 1);
    io.sized(p.cand.face, "candidate faces", ns * p.master->faceCount());
    io.sized(p.near, "near slaves", ns);
    io.fixed(p.ft, "tangential forces");
    io.fixed(p.et, "stick energies");
    io.count(p.res.size(), "slave results");
    for (auto& r : p.res) visitResult(io, r);
    io.value(p.released);
    if constexpr (Io::kReading) checkPass(p);
  }
  io.tag("END.");
}

void writeContactState(const ContactInterface& c, ByteWriter& out) {
  visitState(out, const_cast<ContactInterface&>(c));  // the writer only reads
}

void readContactState(ContactInterface& c, ByteReader& in) { visitState(in, c); }

}  // namespace rw
