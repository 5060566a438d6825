// The run driver's section of a checkpoint (cases/checkpoint/checkpoint_file.hpp
// "user section"): every RunState member the solver snapshot does not hold — the
// settling result, static load, phase, rolling step, start time, speed and spin,
// output schedule and counters, the history rows, the field outputs written, the
// energy baseline and largest residual — plus the wall time spent so far [s].
// Written with ByteWriter, read back with ByteReader (kernels/byte_stream.hpp) by the
// same visitor; a foreign or truncated section throws StateFormatError naming what.
// The reader overwrites those members of a RunState whose model is already built.
#pragma once

#include "cases/run/run_state.hpp"

#include <cstddef>
#include <span>
#include <vector>

namespace rw {

std::vector<std::byte> write_run_state(const RunState& s, double wall_s);
// Returns the stored wall time [s].
double read_run_state(RunState& s, std::span<const std::byte> bytes);

}  // namespace rw
