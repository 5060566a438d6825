// RunState: every mutable thing of one `railweld run`, reachable from one object
// (a checkpoint writes it, a restart reads it back): the case, the assembled model
// (Domain + contact, owned by TrackModel), the settling result, the phase, the
// step counter and rolling start time, the output schedule and counters, the
// history rows so far (they are the probes' accumulators: every per-window figure
// of the summary is recomputed from them) and the energy baseline. Scratch
// buffers for the field output live here too, sized once (no allocation per step).
// Owning value type; not copyable (the contact borrows the Domain).
#pragma once

#include "cases/assembly/track_model.hpp"
#include "cases/config/case_config.hpp"
#include "cases/run/settling.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace rw {

enum class RunPhase { kAssembled, kSettled, kRolling, kDone, kFailed };

// One history.csv row (SI; energies in J at the row's time).
struct HistoryRow {
  double t_s = 0.0;            // time since the start of rolling
  double x_m = 0.0;            // hub reference node x from the weld centre
  double fz_N = 0.0;           // vertical contact force on the wheel, + compression
  double fx_N = 0.0, fy_N = 0.0;
  double area_m2 = 0.0;
  double axle_dz_m = 0.0;      // hub reference node z displacement (from the mesh)
  double load_dz_m = 0.0;      // load mass z displacement
  double dt_s = 0.0;           // last time step
  double kinetic = 0.0, internal = 0.0, plastic = 0.0, hourglass = 0.0, bulk_viscosity = 0.0, spring = 0.0,
         damping = 0.0, contact = 0.0, friction = 0.0, external_work = 0.0;
  double balance = 0.0;        // energy residual since the start of rolling / reference
  // Von Mises probe: the largest element stress over wheel and rail (weld included).
  double vm_max_Pa = 0.0;
  std::int32_t vm_element = -1;  // mesh element id
  double vm_x_m = 0.0, vm_y_m = 0.0;  // its current centroid
};

struct FieldRecord {
  double t_s = 0.0;
  std::string file;  // relative to the run folder: fields/NAME.vtu
};

struct RunState {
  CaseConfig config;
  TrackModel model;
  SettleResult settling;
  double static_load_N = 0.0;  // vertical contact force after settling

  RunPhase phase = RunPhase::kAssembled;
  std::int64_t step = 0;        // rolling steps taken
  double t0_s = 0.0;            // Domain time at the start of rolling
  double speed_m_per_s = 0.0;
  double spin_rad_per_s = 0.0;

  // Output schedule: rows and field outputs are due every interval of wheel travel
  // from x0_m; the next wheel x for each and how many were due so far.
  double x0_m = 0.0;
  double next_history_x_m = 0.0;
  double next_field_x_m = 0.0;
  std::int64_t history_count = 0;
  std::int64_t field_count = 0;
  std::vector<HistoryRow> history;
  std::vector<FieldRecord> fields;

  // Energy baseline at the start of rolling.
  double residual0_J = 0.0;
  double max_balance = 0.0;  // largest |balance| so far

  std::string failure;  // one-line diagnosis when phase == kFailed

  // Scratch for the probes and field output (mesh nodes x 3, elements).
  std::vector<double> node_pressure;  // Domain node count
  std::vector<double> element_vm;     // mesh element count
};

}  // namespace rw
