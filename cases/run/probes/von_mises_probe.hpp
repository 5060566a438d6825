// Von Mises probe: the largest element von Mises stress over the wheel and the rail
// (weld metal included; the slab excluded) at the current state, with its element
// and current centroid, into a history row. Uses RunState::element_vm as scratch;
// lowest element id wins ties (deterministic).
#pragma once

#include "cases/run/run_state.hpp"

namespace rw {

void probe_von_mises(RunState& s, HistoryRow& row);

}  // namespace rw
