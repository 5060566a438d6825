// Rolling driver (cases/README.md "Run"): turns the settled state into the rolling
// one and advances it.
// start_rolling: restores the primary suspension (spring and dashpot, the load node
// moved down with the hub so the spring starts undeflected and its preload still
// carries the load), gives the wheel (hub, bore and every wheel node) the rigid
// motion v = V e_x + omega x r, omega = V/R about +y, sets the hub's x translation
// (run.drive = "prescribed": held at V; "free": free) and frees its spin, gives the
// load mass x the hub's speed, sets solver.fixed_time_step_s, and takes the energy
// baseline. Friction acts throughout (settling holds the hub in x and spin).
// roll_step: one Domain step; in free drive the load mass x follows the hub's x speed.
// resume_rolling: on a freshly assembled model whose solver state was just restored
// from a rolling checkpoint (cases/checkpoint), sets what the snapshot does not hold:
// the suspension coefficients (the bulk viscosity is the assembled one, as in rolling).
#pragma once

#include "cases/run/run_state.hpp"
#include "kernels/step_status.hpp"

namespace rw {

void start_rolling(RunState& s);
StepStatus roll_step(RunState& s);
void resume_rolling(RunState& s);

// Hub reference node x (the wheel position of the history) [m].
double wheel_x(const RunState& s);

}  // namespace rw
