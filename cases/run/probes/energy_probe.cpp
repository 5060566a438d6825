#include "cases/run/probes/energy_probe.hpp"

#include <algorithm>
#include <cmath>

namespace rw {

void probe_energy(RunState& s, HistoryRow& row) {
  const EnergyLedger e = s.model.domain->energy();
  row.kinetic = e.kinetic, row.internal = e.internal, row.plastic = e.plastic, row.hourglass = e.hourglass;
  row.bulk_viscosity = e.bulk_viscosity, row.spring = e.spring, row.damping = e.damping;
  row.contact = e.contributor_stored, row.friction = e.contributor_dissipated;
  row.external_work = e.external_work;
  // The baseline is the ledger after the first rolling step (rolling_step sets it).
  row.balance = s.step > 0 && e.reference > 0 ? (e.residual - s.residual0_J) / e.reference : 0.0;
  s.max_balance = std::max(s.max_balance, std::abs(row.balance));
}

}  // namespace rw
