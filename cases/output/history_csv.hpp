// history.csv of a run folder (cases/pictures/run_layout.hpp): one header row of
// column names with their unit as suffix (Fz_N: vertical contact force on the
// wheel, + compression; E_*_J energy terms of the Domain's ledger; energy_residual:
// balance residual since the start of rolling over the ledger's reference, -), then
// one row per HistoryRow, numbers with 17 significant digits (exact round trip).
#pragma once

#include "cases/run/run_state.hpp"

#include <span>
#include <string>

namespace rw::output {

std::string history_csv(std::span<const HistoryRow> rows);

}  // namespace rw::output
