// Static settling of an assembled TrackModel at its start position (cases/README.md
// "Settling"): dynamic relaxation with the suspension replaced by its static force
// (the spring's preload; TrackModel is built that way), the hub held in x and spin,
// masses scaled so that the step is solver.settle_time_step_ratio times the physical
// one, and mass-proportional damping alpha = 2 omega, omega the Rayleigh quotient of
// the displacement increment between two checks (du.(f_prev - f) / du.M du: it tends
// to the lowest mode the load excites, the wheel bouncing on the track), re-estimated
// every kSettleCheckSteps steps. Converged when the residual force, max(|f| over free DOFs
// (L2), |net force on the wheel|), is below run.settle_tolerance x the static wheel
// load and the kinetic energy below run.settle_tolerance x the work done by the loads.
// Bulk viscosity is off while settling and restored on return. On return the masses
// are physical again, damping is off and the contact's critical
// step is rescanned; the state is the settled one (velocities as they were).
#pragma once

#include "cases/assembly/track_model.hpp"
#include "cases/config/case_config.hpp"
#include "kernels/step_status.hpp"

#include <cstdint>
#include <functional>

namespace rw {

inline constexpr int kSettleCheckSteps = 25;

struct SettleResult {
  bool converged = false;
  std::int64_t steps = 0;
  double residual_ratio = 0.0;   // residual force / static wheel load at the last check
  double kinetic_ratio = 0.0;    // kinetic energy / work of the loads at the last check
  double wheel_load_N = 0.0;     // vertical contact force on the wheel at the end
  double omega_per_s = 0.0;      // last Rayleigh estimate [rad/s]
  double dt_s = 0.0;             // settling step [s]
  double physical_dt_s = 0.0;    // critical element step without mass scaling x safety [s]
  StepStatus failure;            // a failed step (result != kOk), else the last status
};

// progress(steps, residual_ratio) is called at every check.
SettleResult settle(TrackModel& tm, const CaseConfig& c,
                    const std::function<void(std::int64_t, double)>& progress = {});

}  // namespace rw
