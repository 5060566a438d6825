// Energy probe: the Domain's energy ledger terms at the last step into a history
// row (contact: penalty + stick energy stored; friction: dissipated), and the
// balance residual over the rolling phase: (residual - residual at the start of
// rolling, i.e. after its first step) / the ledger's reference (0 before that step),
// updating RunState::max_balance.
#pragma once

#include "cases/run/run_state.hpp"

namespace rw {

void probe_energy(RunState& s, HistoryRow& row);

}  // namespace rw
