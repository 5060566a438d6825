#include "cases/run/rolling.hpp"

#include <vector>

namespace rw {

double wheel_x(const RunState& s) { return s.model.domain->nodes.x[s.model.hub_node]; }

namespace {

void set_suspension(TrackModel& m) {
  m.domain->springs.kz[m.suspension_spring] = m.suspension_stiffness;
  m.domain->springs.cz[m.suspension_spring] = m.suspension_damping;
}

}  // namespace

void start_rolling(RunState& s) {
  TrackModel& m = s.model;
  Domain& d = *m.domain;
  NodeState& n = d.nodes;
  const std::int32_t h = m.hub_node, l = m.load_node;
  s.speed_m_per_s = s.config.run.speed_kmh / 3.6;
  s.spin_rad_per_s = s.speed_m_per_s / m.rolling_radius;
  const double v = s.speed_m_per_s, w = s.spin_rad_per_s;

  set_suspension(m);
  n.z[l] = n.z0[l] + (n.z[h] - n.z0[h]);

  // Rigid motion of the wheel about the hub reference node: v + (0, w, 0) x r.
  std::vector<std::uint8_t> wheel(n.count, 0);
  for (std::size_t e = 0; e < m.mesh.element_count(); ++e)
    if (m.mesh.part[e] == mesh::kPartWheel)
      for (int k = 0; k < 8; ++k) wheel[static_cast<std::size_t>(m.mesh.hex[8 * e + k])] = 1;
  wheel[static_cast<std::size_t>(h)] = 1;
  for (std::size_t i = 0; i < n.count; ++i) {
    if (!wheel[i]) continue;
    n.vx[i] = v + w * (n.z[i] - n.z[h]);
    n.vy[i] = 0.0;
    n.vz[i] = -w * (n.x[i] - n.x[h]);
  }
  n.vx[l] = v, n.vy[l] = 0.0, n.vz[l] = n.vz[h];

  RigidBody& hub = d.rigid_bodies[m.hub_body];
  const bool prescribed = s.config.run.drive == Drive::kPrescribed;
  hub.spec.translation = {prescribed ? DofMode::kPrescribed : DofMode::kFree, DofMode::kFixed, DofMode::kFree};
  hub.spec.velocity = {v, 0.0, 0.0};
  hub.spec.rotation = {DofMode::kFixed, DofMode::kFree, DofMode::kFixed};
  hub.omega = {0.0, w, 0.0};
  // L = R I R^T omega (global).
  const Mat3& r = hub.orientation;
  const Mat3& ib = hub.inertia_body;
  Vec3 rt_w{}, i_rt_w{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) rt_w[i] += r[3 * j + i] * hub.omega[j];
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) i_rt_w[i] += ib[3 * i + j] * rt_w[j];
  for (int i = 0; i < 3; ++i) {
    hub.angular_momentum[i] = 0.0;
    for (int j = 0; j < 3; ++j) hub.angular_momentum[i] += r[3 * i + j] * i_rt_w[j];
  }
  d.constraints[m.load_constraint].velocity = {v, 0.0, 0.0};
  d.time_step.fixed_dt = s.config.solver.fixed_time_step_s;

  s.t0_s = d.time();
  s.step = 0;
  s.phase = RunPhase::kRolling;
  s.x0_m = s.next_history_x_m = s.next_field_x_m = wheel_x(s);
  s.history_count = s.field_count = 0;
  s.residual0_J = 0.0;
  s.max_balance = 0.0;
}

StepStatus roll_step(RunState& s) {
  Domain& d = *s.model.domain;
  if (s.config.run.drive == Drive::kFree)
    d.constraints[s.model.load_constraint].velocity[0] = d.nodes.vx[s.model.hub_node];
  const StepStatus st = d.step();
  if (st.ok()) ++s.step;
  if (s.step == 1) s.residual0_J = d.energy().residual;
  return st;
}

void resume_rolling(RunState& s) {
  set_suspension(s.model);
}

}  // namespace rw
