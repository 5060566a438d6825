#include "kernels/contact/contact_interface.hpp"

#include "kernels/contact/contact_pass.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace rw {

namespace {

using contact::dot3;

// A slave whose closest point is on the boundary of the master surface counts as over
// or under it while its offset parallel to the face is below this fraction of its
// distance from the face plane (about 3 degrees off the normal).
constexpr double kBesideTolerance = 0.05;

// Slaves in contact range below which one thread evaluates them (a thread team's start
// and barrier cost more than a few hundred closest-point evaluations).
constexpr std::int64_t kParallelSlaves = 512;

void cross3(const double* u, const double* v, double* c) {
  c[0] = u[1] * v[2] - u[2] * v[1];
  c[1] = u[2] * v[0] - u[0] * v[2];
  c[2] = u[0] * v[1] - u[1] * v[0];
}

void corners(const NodeState& nodes, const std::array<std::int32_t, 3>& t, double (*x)[3]) {
  for (int k = 0; k < 3; ++k) x[k][0] = nodes.x[t[k]], x[k][1] = nodes.y[t[k]], x[k][2] = nodes.z[t[k]];
}

// Unit normal of a triangle at the current positions (zero when degenerate).
void unitNormal(const NodeState& nodes, const std::array<std::int32_t, 3>& t, double* n) {
  double x[3][3];
  corners(nodes, t, x);
  const double u[3] = {x[1][0] - x[0][0], x[1][1] - x[0][1], x[1][2] - x[0][2]};
  const double v[3] = {x[2][0] - x[0][0], x[2][1] - x[0][1], x[2][2] - x[0][2]};
  cross3(u, v, n);
  const double l = std::sqrt(dot3(n, n));
  for (int k = 0; k < 3; ++k) n[k] = l > 0.0 ? n[k] / l : 0.0;
}

// Angle-weighted normal at local vertex v (Baerentzen-Aanaes pseudo-normal, unnormalised).
void vertexPseudoNormal(const SurfaceTopology& m, const NodeState& nodes, std::int32_t v, double* n) {
  n[0] = n[1] = n[2] = 0.0;
  const std::int32_t node = m.nodes[v];
  for (std::int32_t j = m.vtri_offset[v]; j < m.vtri_offset[v + 1]; ++j) {
    const auto& t = m.tri[m.vtri[j]];
    const int k = t[0] == node ? 0 : (t[1] == node ? 1 : 2);
    double x[3][3], tn[3];
    corners(nodes, t, x);
    const double* o = x[k];
    const double* p = x[(k + 1) % 3];
    const double* q = x[(k + 2) % 3];
    const double u[3] = {p[0] - o[0], p[1] - o[1], p[2] - o[2]};
    const double w[3] = {q[0] - o[0], q[1] - o[1], q[2] - o[2]};
    const double c = dot3(u, w) / std::sqrt(dot3(u, u) * dot3(w, w));
    const double angle = std::acos(std::clamp(c, -1.0, 1.0));
    unitNormal(nodes, t, tn);
    for (int d = 0; d < 3; ++d) n[d] += angle * tn[d];
  }
}

// Closest point of the master surface among the candidate faces, with the signed gap
// and the unit normal (gradient of the signed distance). valid = false when there is
// no candidate or the closest point is on the surface's boundary (the node is beside
// the surface, not over or under it).
struct Closest {
  bool valid = false;
  std::int32_t tri = -1;
  double w[3] = {0, 0, 0};
  double g = 0.0;
  double n[3] = {0, 0, 0};
};

Closest closestOnSurface(const SurfaceTopology& m, const NodeState& nodes, const double* p,
                         const std::int32_t* faces, std::int32_t nfaces) {
  Closest best;
  double best_d2 = std::numeric_limits<double>::infinity();
  contact::TriClosest bc{};
  for (std::int32_t j = 0; j < nfaces; ++j)
    for (int k = 0; k < 2; ++k) {
      const std::int32_t t = 2 * faces[j] + k;
      double x[3][3];
      corners(nodes, m.tri[t], x);
      const contact::TriClosest c = contact::closestPointOnTriangle(p, x[0], x[1], x[2]);
      if (c.dist2 < best_d2) best_d2 = c.dist2, bc = c, best.tri = t;
    }
  if (best.tri < 0) return best;
  const double d[3] = {p[0] - bc.point[0], p[1] - bc.point[1], p[2] - bc.point[2]};
  double tn[3];
  unitNormal(nodes, m.tri[best.tri], tn);
  for (int k = 0; k < 3; ++k) best.w[k] = bc.weight[k];
  if (bc.feature == contact::TriFeature::kFace) {
    best.valid = true;
    best.g = dot3(d, tn);
    for (int k = 0; k < 3; ++k) best.n[k] = tn[k];
    return best;
  }
  double pn[3];  // pseudo-normal of the edge or corner
  const int f = static_cast<int>(bc.feature);
  const bool edge = f <= static_cast<int>(contact::TriFeature::kEdge2);
  const std::int32_t other = edge ? m.nbr[best.tri][f - 1] : -1;
  const std::int32_t v = edge ? -1 : m.local[m.tri[best.tri][f - static_cast<int>(contact::TriFeature::kVertex0)]];
  if (edge ? other < 0 : m.boundary[v] != 0) {
    // On the surface's boundary: over or under the face when the offset is (nearly)
    // along its normal (a node on a symmetry plane, rounding), else beside the surface.
    const double dn = dot3(d, tn);
    const double off[3] = {d[0] - dn * tn[0], d[1] - dn * tn[1], d[2] - dn * tn[2]};
    if (dot3(off, off) > kBesideTolerance * kBesideTolerance * dn * dn) return best;
    best.valid = true;
    best.g = dn;
    for (int k = 0; k < 3; ++k) best.n[k] = tn[k];
    return best;
  }
  if (edge) {
    double on[3];
    unitNormal(nodes, m.tri[other], on);
    for (int k = 0; k < 3; ++k) pn[k] = tn[k] + on[k];
  } else {
    vertexPseudoNormal(m, nodes, v, pn);
  }
  const double dist = std::sqrt(best_d2);
  if (!(dist > 0.0)) return best;  // on the surface: no gap, no direction
  const double s = dot3(d, pn) < 0.0 ? -1.0 : 1.0;
  best.valid = true;
  best.g = s * dist;
  for (int k = 0; k < 3; ++k) best.n[k] = s * d[k] / dist;
  return best;
}

// Tangential displacement of slave s relative to the point w of master triangle tri over
// the last step, x_n - x_{n-1} = dt_prev v_{n-1/2}, projected on the plane normal to n.
void tangentialSlip(const NodeState& nodes, std::int32_t s, const std::array<std::int32_t, 3>& tri, const double* w,
                    const double* n, double dt_prev, double* du) {
  du[0] = nodes.vx[s], du[1] = nodes.vy[s], du[2] = nodes.vz[s];
  for (int a = 0; a < 3; ++a) {
    du[0] -= w[a] * nodes.vx[tri[a]];
    du[1] -= w[a] * nodes.vy[tri[a]];
    du[2] -= w[a] * nodes.vz[tri[a]];
  }
  const double dn = dot3(du, n);
  for (int k = 0; k < 3; ++k) du[k] = dt_prev * (du[k] - dn * n[k]);
}

}  // namespace

std::string PenetrationReport::describe() const {
  std::ostringstream s;
  if (count == 0) return "contact: no initial penetration";
  s << "contact: " << count << " node(s) initially inside the other body, deepest " << max_depth * 1e3
    << " mm at node " << node << " (" << position[0] << ", " << position[1] << ", " << position[2] << ") m of surface "
    << (surface == 0 ? "a" : "b") << ", under face " << face;
  return s.str();
}

ContactInterface::ContactInterface(const Domain& domain, const ContactSurface& a, const ContactSurface& b,
                                   ContactParams params)
    : domain_(domain), params_(params) {
  const ContactParams& p = params_;
  if (!(p.penalty_factor > 0.0 && std::isfinite(p.penalty_factor)))
    throw std::invalid_argument("contact: penalty factor " + std::to_string(p.penalty_factor) + ", expected > 0");
  if (!(p.friction >= 0.0 && std::isfinite(p.friction)))
    throw std::invalid_argument("contact: friction coefficient " + std::to_string(p.friction) + ", expected >= 0");
  if (!(p.stick_stiffness_ratio > 0.0 && std::isfinite(p.stick_stiffness_ratio)))
    throw std::invalid_argument("contact: stick stiffness ratio " + std::to_string(p.stick_stiffness_ratio) +
                                ", expected > 0");
  if (!(p.search_radius >= 0.0 && std::isfinite(p.search_radius)))
    throw std::invalid_argument("contact: search radius " + std::to_string(p.search_radius) +
                                " m, expected > 0 (or 0 for half the shortest edge)");
  a_ = buildSurfaceTopology(a, domain.nodes);
  b_ = buildSurfaceTopology(b, domain.nodes);
  for (std::int32_t n : a_.nodes)
    if (b_.local[n] >= 0)
      throw std::invalid_argument("contact: node " + std::to_string(n) + " is on both surfaces '" + a_.name +
                                  "' and '" + b_.name + "' (the bodies must be distinct)");
  radius_ = p.search_radius > 0.0 ? p.search_radius : 0.5 * std::min(a_.min_edge, b_.min_edge);

  const std::size_t nn = domain.nodes.count;
  search_b_ = std::make_unique<ContactSearch>(b_.quads, nn, p.bvh_b);
  if (p.both_directions) search_a_ = std::make_unique<ContactSearch>(a_.quads, nn, p.bvh_a);
  auto addPass = [&](const SurfaceTopology& s, const SurfaceTopology& m, ContactSearch* srch, int body) {
    auto ps = std::make_unique<Pass>();
    ps->slave = &s, ps->master = &m, ps->search = srch, ps->slave_body = body;
    ps->weight = p.both_directions ? 0.5 : 1.0;
    const std::size_t ns = s.nodes.size();
    ps->near.reserve(ns);
    ps->ft.assign(3 * ns, 0.0);
    ps->et.assign(ns, 0.0);
    ps->res.assign(ns, {});
    passes_.push_back(std::move(ps));
  };
  addPass(a_, b_, search_b_.get(), 0);
  if (p.both_directions) addPass(b_, a_, search_a_.get(), 1);
}

ContactInterface::~ContactInterface() = default;

std::string ContactInterface::name() const { return "contact '" + a_.name + "' / '" + b_.name + "'"; }

ContributorEnergy ContactInterface::energy() const {
  return {out_.penalty_energy + out_.stick_energy, out_.friction_dissipation};
}

double ContactInterface::critical_dt() const { return dt_crit_; }

double ContactInterface::maxSpeed(const NodeState& nodes, const SurfaceTopology& s) const {
  // Serial: a few microseconds for 10^4 nodes, less than waking a thread team.
  double v2 = 0.0;
  const std::size_t n = s.nodes.size();
  for (std::size_t i = 0; i < n; ++i) {
    const std::int32_t j = s.nodes[i];
    v2 = std::max(v2, nodes.vx[j] * nodes.vx[j] + nodes.vy[j] * nodes.vy[j] + nodes.vz[j] * nodes.vz[j]);
  }
  return std::sqrt(v2);
}

void ContactInterface::search(const NodeState& nodes) {
  search_b_->update(nodes);
  if (search_a_) search_a_->update(nodes);
  for (auto& ps : passes_) {
    Pass& P = *ps;
    P.search->query(nodes, P.slave->nodes, radius_, P.cand);
    // Slaves that leave the candidate set give back their stick energy.
    const std::size_t ns = P.slave->nodes.size();
    for (std::size_t i = 0; i < ns; ++i)
      if (P.cand.offset[i + 1] == P.cand.offset[i] && P.et[i] != 0.0) {
        P.released += P.et[i];
        P.et[i] = 0.0;
        P.ft[3 * i] = P.ft[3 * i + 1] = P.ft[3 * i + 2] = 0.0;
      }
    P.near.clear();
    for (std::size_t i = 0; i < ns; ++i)
      if (P.cand.offset[i + 1] > P.cand.offset[i]) P.near.push_back(static_cast<std::int32_t>(i));
  }
  ++out_.searches;
  out_.travel = 0.0;
  out_.steps_since_search = 0;
}

void ContactInterface::add_forces(NodeState& nodes, double t, double /*dt*/) {
  const double dt_prev = started_ ? t - t_last_ : 0.0;  // t_n - t_{n-1}: x_n - x_{n-1} = dt_prev v_{n-1/2}
  // Search when due: the nearest unlisted face was > radius away at the last search and
  // a slave and a face close in on each other by at most the two surfaces' top speeds.
  if (started_) {
    out_.travel += (maxSpeed(nodes, a_) + maxSpeed(nodes, b_)) * dt_prev;
    ++out_.steps_since_search;
  }
  if (!started_ || out_.travel + out_.max_penetration >= radius_) {
    search(nodes);
    updateCriticalDt();
  }
  started_ = true;
  t_last_ = t;

  const double mu = params_.friction, ratio = params_.stick_stiffness_ratio, factor = params_.penalty_factor;
  for (auto& ps : passes_) {
    Pass& P = *ps;
    const SurfaceTopology& S = *P.slave;
    const SurfaceTopology& M = *P.master;
    const std::int64_t nnear = static_cast<std::int64_t>(P.near.size());
#pragma omp parallel for schedule(static) if (nnear > kParallelSlaves)
    for (std::int64_t j = 0; j < nnear; ++j) {
      const std::int32_t i = P.near[j];
      const std::int32_t s = S.nodes[i];
      const double p[3] = {nodes.x[s], nodes.y[s], nodes.z[s]};
      const std::int32_t o = P.cand.offset[i];
      const Closest c = closestOnSurface(M, nodes, p, P.cand.face.data() + o, P.cand.offset[i + 1] - o);
      Pass::Result& r = P.res[i];
      double* ft = P.ft.data() + 3 * i;
      if (!c.valid || !(c.g < 0.0)) {
        // Open: the stick spring lets go of its energy, and its last force did work over
        // the step just taken (booked as the central difference books it, half of it).
        double released = P.et[i];
        if (r.active && P.et[i] > 0.0) {
          double du[3];
          tangentialSlip(nodes, s, M.tri[r.tri], r.w, r.n, dt_prev, du);
          released -= 0.5 * dot3(ft, du);
        }
        r.active = false;
        r.dissipated = std::max(0.0, released);
        P.et[i] = 0.0;
        ft[0] = ft[1] = ft[2] = 0.0;
        continue;
      }
      r.active = true;
      r.tri = c.tri;
      for (int k = 0; k < 3; ++k) r.w[k] = c.w[k], r.n[k] = c.n[k];
      r.g = c.g;
      r.k = P.weight * factor * M.penalty_modulus[c.tri / 2] * S.area[i];
      r.fn = -r.k * c.g;
      r.dissipated = 0.0;
      if (mu == 0.0) continue;
      double du[3];
      tangentialSlip(nodes, s, M.tri[c.tri], c.w, c.n, dt_prev, du);
      // Stored force carried into the current tangent plane, its length kept.
      const double fold2 = dot3(ft, ft);
      const double fon = dot3(ft, c.n);
      double frot[3] = {ft[0] - fon * c.n[0], ft[1] - fon * c.n[1], ft[2] - fon * c.n[2]};
      const double lp2 = dot3(frot, frot);
      const double scale = lp2 > 0.0 ? std::sqrt(fold2 / lp2) : 0.0;
      for (int k = 0; k < 3; ++k) frot[k] *= scale;
      // Elastic predictor, return mapping onto the Coulomb cone |F_t| <= mu N.
      const double kt = ratio * r.k;
      double fnew[3] = {frot[0] - kt * du[0], frot[1] - kt * du[1], frot[2] - kt * du[2]};
      const double trial = std::sqrt(dot3(fnew, fnew)), cap = mu * r.fn;
      if (trial > cap)
        for (int k = 0; k < 3; ++k) fnew[k] *= cap / trial;
      // Dissipated = work done on the friction element (trapezoidal, as the central
      // difference books it) minus the change of its stored energy; 0 while sticking.
      const double enew = dot3(fnew, fnew) / (2.0 * kt);
      const double work = -0.5 * ((frot[0] + fnew[0]) * du[0] + (frot[1] + fnew[1]) * du[1] + (frot[2] + fnew[2]) * du[2]);
      r.dissipated = std::max(0.0, work - (enew - P.et[i]));
      P.et[i] = enew;
      for (int k = 0; k < 3; ++k) ft[k] = fnew[k];
    }
  }

  // Forces and outputs, serially in slave order (deterministic sums, race-free scatter).
  ContactOutput& o = out_;
  o.time = t;
  o.normal_force = {};
  o.tangential_force = {};
  o.area = 0.0;
  o.active = 0;
  o.max_penetration = o.mean_penetration = 0.0;
  o.max_penetration_node = -1;
  o.penalty_energy = o.stick_energy = 0.0;
  double* f[3] = {nodes.fx.data(), nodes.fy.data(), nodes.fz.data()};
  for (auto& ps : passes_) {
    Pass& P = *ps;
    const int sb = P.slave_body, mb = 1 - sb;
    o.friction_dissipation += P.released;
    P.released = 0.0;
    for (std::int32_t i : P.near) {
      const Pass::Result& r = P.res[i];
      o.friction_dissipation += r.dissipated;
      if (!r.active) continue;
      const std::int32_t s = P.slave->nodes[i];
      const auto& tri = P.master->tri[r.tri];
      const double* ft = P.ft.data() + 3 * i;
      for (int k = 0; k < 3; ++k) {
        const double fk = r.fn * r.n[k] + ft[k];
        f[k][s] += fk;
        for (int a = 0; a < 3; ++a) f[k][tri[a]] -= r.w[a] * fk;
        o.normal_force[sb][k] += r.fn * r.n[k];
        o.normal_force[mb][k] -= r.fn * r.n[k];
        o.tangential_force[sb][k] += ft[k];
        o.tangential_force[mb][k] -= ft[k];
      }
      o.area += P.weight * P.slave->area[i];
      ++o.active;
      o.mean_penetration -= r.g;
      if (-r.g > o.max_penetration) o.max_penetration = -r.g, o.max_penetration_node = s;
      o.penalty_energy += 0.5 * r.k * r.g * r.g;
      o.stick_energy += P.et[i];
    }
  }
  if (o.active > 0) o.mean_penetration /= o.active;
}

void ContactInterface::updateCriticalDt() {
  const AlignedVector<double>& m = domain_.inertialMass();
  if (m.size() < domain_.nodes.count)
    throw std::logic_error("contact: the Domain has no inertial masses yet (call Domain::finalize before stepping)");
  const double kscale = params_.penalty_factor * std::max(1.0, params_.stick_stiffness_ratio);
  double dt = std::numeric_limits<double>::infinity();
  for (const auto& ps : passes_) {
    const Pass& P = *ps;
    for (std::int32_t i : P.near) {
      const double ms = m[P.slave->nodes[i]], area = P.slave->area[i];
      const double inv_s = ms > 0.0 ? 1.0 / ms : 0.0;
      for (std::int32_t j = P.cand.offset[i]; j < P.cand.offset[i + 1]; ++j) {
        const std::int32_t f = P.cand.face[j];
        double inv_m = 0.0;  // the lightest corner (a massless, constrained corner does not move)
        for (std::int32_t n : P.master->quads[f])
          if (m[n] > 0.0) inv_m = std::max(inv_m, 1.0 / m[n]);
        // omega^2 = k (1/m_s + 1/m_m) of the pair (README.md: why the elements' own
        // stiffness at the same nodes needs no extra margin).
        const double w2 = kscale * P.master->penalty_modulus[f] * area * (inv_s + inv_m);
        if (w2 > 0.0) dt = std::min(dt, 2.0 / std::sqrt(w2));
      }
    }
  }
  dt_crit_ = dt;
}

void ContactInterface::nodalPressure(std::span<double> p) const {
  if (p.size() != domain_.nodes.count)
    throw std::invalid_argument("contact pressure: " + std::to_string(p.size()) + " values, expected one per node (" +
                                std::to_string(domain_.nodes.count) + ")");
  std::fill(p.begin(), p.end(), 0.0);
  for (const auto& ps : passes_) {
    const Pass& P = *ps;
    for (std::int32_t i : P.near) {
      const Pass::Result& r = P.res[i];
      if (!r.active) continue;
      p[P.slave->nodes[i]] += r.fn;
      const auto& tri = P.master->tri[r.tri];
      for (int a = 0; a < 3; ++a) p[tri[a]] += r.w[a] * r.fn;
    }
  }
  for (const SurfaceTopology* s : {&a_, &b_})
    for (std::size_t v = 0; v < s->nodes.size(); ++v) p[s->nodes[v]] /= s->area[v];
}

PenetrationReport ContactInterface::scanPenetration(const NodeState& nodes) {
  search(nodes);
  if (domain_.inertialMass().size() >= domain_.nodes.count) updateCriticalDt();
  PenetrationReport rep;
  for (const auto& ps : passes_) {
    const Pass& P = *ps;
    for (std::int32_t i : P.near) {
      const std::int32_t s = P.slave->nodes[i];
      const double p[3] = {nodes.x[s], nodes.y[s], nodes.z[s]};
      const std::int32_t o = P.cand.offset[i];
      const Closest c = closestOnSurface(*P.master, nodes, p, P.cand.face.data() + o, P.cand.offset[i + 1] - o);
      if (!c.valid || !(c.g < 0.0)) continue;
      ++rep.count;
      if (-c.g > rep.max_depth) {
        rep.max_depth = -c.g;
        rep.node = s;
        rep.position = {p[0], p[1], p[2]};
        rep.surface = P.slave_body;
        rep.face = c.tri / 2;
      }
    }
  }
  return rep;
}

}  // namespace rw
