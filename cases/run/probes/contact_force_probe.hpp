// Contact force probe: the wheel/rail contact resultant on the wheel at the last
// step (normal + tangential; z positive = compression), the contact area, and the
// axle and load-mass vertical displacements, into a history row. Read-only.
#pragma once

#include "cases/assembly/track_model.hpp"
#include "cases/run/run_state.hpp"

namespace rw {

void probe_contact_force(const TrackModel& m, HistoryRow& row);

// Vertical contact force on the wheel [N], + compression.
double wheel_vertical_force(const TrackModel& m);

}  // namespace rw
