#include "cases/run/settling.hpp"

#include "kernels/hex_forces.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace rw {

namespace {

// Per node and axis: 1 when the DOF moves under its own nodal force (not in a velocity
// constraint, not a rigid-body node: those are carried by the body's resultant).
std::vector<std::uint8_t> free_dofs(const Domain& d) {
  std::vector<std::uint8_t> f(3 * d.nodes.count, 1);
  for (const VelocityConstraint& c : d.constraints)
    for (std::int32_t n : c.nodes)
      for (int a = 0; a < 3; ++a)
        if (c.dof[a]) f[3 * static_cast<std::size_t>(n) + a] = 0;
  for (const RigidBody& b : d.rigid_bodies) {
    for (int a = 0; a < 3; ++a) f[3 * static_cast<std::size_t>(b.spec.reference_node) + a] = 0;
    for (std::int32_t n : b.spec.members)
      for (int a = 0; a < 3; ++a) f[3 * static_cast<std::size_t>(n) + a] = 0;
  }
  return f;
}

double vertical_contact_force_on_wheel(const ContactInterface& contact) {
  const ContactOutput& o = contact.output();
  return o.normal_force[0][2] + o.tangential_force[0][2];
}

// Dynamic-relaxation mass scales: every element at the same stable step dt (its nodes
// at least (dt / dt_e)^2 times their physical mass: the small elements heavier, the large
// ones lighter), plus, per spring and dashpot, the mass k dt^2 / 4 + c dt / 2 that keeps
// it stable at dt on its own (twice that at each end of a two-node spring); the element
// and spring shares add, so the assembled system is stable at dt (the largest eigenvalue
// is bounded by the largest element's). Rigid bodies get one scale (their largest).
std::vector<double> relaxation_mass_scale(const Domain& d, double dt) {
  const std::size_t nn = d.nodes.count;
  std::vector<double> sc(nn, 0.0);
  for (const HexBlock& b : d.blocks)
    for (std::size_t e = 0; e < b.count; ++e) {
      const double q = dt / stableDtOfElem(d.nodes, b, e);
      for (int k = 0; k < 8; ++k) sc[b.conn[k][e]] = std::max(sc[b.conn[k][e]], q * q);
    }
  for (double& v : sc)
    if (v == 0.0) v = 1.0;  // no element: point masses keep theirs
  const SpringSet& sp = d.springs;
  for (std::size_t k = 0; k < sp.size(); ++k) {
    const double kk = std::max({sp.kx[k], sp.ky[k], sp.kz[k]}), cc = std::max({sp.cx[k], sp.cy[k], sp.cz[k]});
    const double need = (kk * dt * dt / 4 + cc * dt / 2) * (sp.node_b[k] == kGround ? 1.0 : 2.0);
    for (std::int32_t n : {sp.node_a[k], sp.node_b[k]})
      if (n != kGround && d.nodes.mass[n] > 0) sc[n] += need / d.nodes.mass[n];
  }
  for (const RigidBody& rb : d.rigid_bodies) {
    double m = sc[rb.spec.reference_node];
    for (std::int32_t n : rb.spec.members) m = std::max(m, sc[n]);
    sc[rb.spec.reference_node] = m;
    for (std::int32_t n : rb.spec.members) sc[n] = m;
  }
  return sc;
}

}  // namespace

SettleResult settle(TrackModel& tm, const CaseConfig& c, const std::function<void(std::int64_t, double)>& progress) {
  Domain& d = *tm.domain;
  SettleResult r;
  const double load = tm.static_load_N();
  const double tol = c.run.settle_tolerance;
  const std::size_t nn = d.nodes.count;

  double dt_elem = std::numeric_limits<double>::infinity();
  for (const HexBlock& b : d.blocks)
    for (std::size_t e = 0; e < b.count; ++e) dt_elem = std::min(dt_elem, stableDtOfElem(d.nodes, b, e));
  r.physical_dt_s = d.time_step.safety * dt_elem;
  // Dynamic-relaxation masses (the static state does not depend on them), bulk viscosity off.
  for (HexBlock& b : d.blocks) b.bulk_viscosity = {0.0, 0.0};
  std::vector<double> sc = relaxation_mass_scale(d, dt_elem);
  d.setMassScale(sc);
  tm.contact->scanPenetration(d.nodes);
  if (const double dt_c = tm.contact->critical_dt(); dt_c < dt_elem) {
    // The penalty springs: the contact surfaces' nodes heavier until the contact step is the elements'.
    const double lift = 1.05 * (dt_elem / dt_c) * (dt_elem / dt_c);
    for (int k = 0; k < 2; ++k)
      for (std::int32_t n : tm.contact->surface(k).nodes) sc[n] *= lift;
    d.setMassScale(sc);
    tm.contact->scanPenetration(d.nodes);
  }
  const std::vector<std::uint8_t> free = free_dofs(d);
  std::vector<std::int32_t> wheel_nodes;  // free nodes of the wheel's elements
  {
    std::vector<std::uint8_t> in_wheel(nn, 0);
    for (std::size_t b = 0; b < d.blocks.size(); ++b)
      if (tm.mesh.blocks[b].material == mesh::kWheelSteel)
        for (std::size_t e = 0; e < d.blocks[b].count; ++e)
          for (int k = 0; k < 8; ++k) in_wheel[d.blocks[b].conn[k][e]] = 1;
    for (std::size_t i = 0; i < nn; ++i)
      if (in_wheel[i] && free[3 * i]) wheel_nodes.push_back(static_cast<std::int32_t>(i));
  }
  const RigidBody& hub = d.rigid_bodies[tm.hub_body];
  const std::int32_t h = tm.hub_node;
  const std::vector<double> x_start[3] = {{d.nodes.x.begin(), d.nodes.x.begin() + nn},
                                          {d.nodes.y.begin(), d.nodes.y.begin() + nn},
                                          {d.nodes.z.begin(), d.nodes.z.begin() + nn}};
  std::vector<double> f0(3 * nn, 0.0);
  double hub_f0 = 0.0;
  double alpha = 0.0;
  const double* x[3] = {d.nodes.x.data(), d.nodes.y.data(), d.nodes.z.data()};
  const double* v[3] = {d.nodes.vx.data(), d.nodes.vy.data(), d.nodes.vz.data()};
  const double* f[3] = {d.nodes.fx.data(), d.nodes.fy.data(), d.nodes.fz.data()};
  const AlignedVector<double>& mass = d.inertialMass();

  for (std::int64_t s = 0; s < c.solver.settle_max_steps; ++s) {
    const bool check = s % kSettleCheckSteps == kSettleCheckSteps - 1;
    d.mass_damping = check ? 0.0 : alpha;  // the checked step's forces carry no damping
    r.failure = d.step();
    r.steps = s + 1;
    if (!r.failure.ok()) break;
    const double dt = r.failure.dt;
    if (s == 0) {
      for (std::size_t i = 0; i < nn; ++i)
        for (int a = 0; a < 3; ++a) f0[3 * i + a] = f[a][i];
      hub_f0 = hub.force[2];
    }
    if (!check) continue;
    // State at t_n (forces are at t_n, positions already at t_{n+1}).
    double num = 0.0, den = 0.0, res2 = 0.0;
    for (std::size_t i = 0; i < nn; ++i)
      for (int a = 0; a < 3; ++a) {
        if (!free[3 * i + a]) continue;
        const double u = x[a][i] - dt * v[a][i] - x_start[a][i];
        num += u * (f0[3 * i + a] - f[a][i]);
        den += mass[i] * u * u;
        res2 += f[a][i] * f[a][i];
      }
    const double uh = x[2][h] - dt * v[2][h] - x_start[2][h];
    num += uh * (hub_f0 - hub.force[2]);
    den += hub.mass * uh * uh;
    res2 += hub.force[2] * hub.force[2];
    double wheel_net[3] = {0.0, 0.0, hub.force[2]};  // x, y of the hub are held
    for (std::int32_t n : wheel_nodes)
      for (int a = 0; a < 3; ++a) wheel_net[a] += f[a][n];
    if (num > 0.0 && den > 0.0) r.omega_per_s = std::sqrt(num / den);
    alpha = 2.0 * r.omega_per_s;
    const double residual = std::max(std::sqrt(res2), std::hypot(wheel_net[0], wheel_net[1], wheel_net[2]));
    r.residual_ratio = residual / load;
    r.kinetic_ratio = d.energy().kinetic / std::max(load * std::abs(uh), std::numeric_limits<double>::min());
    if (progress) progress(r.steps, r.residual_ratio);
    if (r.residual_ratio < tol && r.kinetic_ratio < tol) {
      r.converged = true;
      break;
    }
  }
  r.dt_s = d.lastDt();
  d.mass_damping = 0.0;
  if (r.failure.ok()) {
    d.setMassScale(std::vector<double>(nn, 1.0));
    tm.contact->scanPenetration(d.nodes);
    r.wheel_load_N = vertical_contact_force_on_wheel(*tm.contact);
  }
  return r;
}

}  // namespace rw
