// Exact snapshot of a Domain's evolving state, for checkpoint and restart: a Domain
// built and finalized from the same model, given the state read back, steps to the
// same bits as the one that wrote it (any thread count).
// Written: time, step index, the previous step, node positions / velocities / forces,
// mass scaling (scales, inertial and inverse masses, element dt factors, spring
// critical step), per block stress, plastic strain and work, hourglass forces and
// volume, rigid body motion and mass state with their DOF modes and prescribed
// values, velocity constraints' DOFs and velocities, nodal loads and their work
// history, gravity, mass damping, time-step control and the energy ledger
// accumulators. Not written: what finalize derives from the model (topology, lumped
// masses, reference positions), checked instead by counts and a CRC-32 fingerprint;
// amplitude functions (the model's, functions of time); contributors' own state
// (contact_state_io.hpp); per-step scratch buffers.
// The byte layout is described by the code of visitState (state_io.cpp); bump
// kDomainStateVersion when it changes.
#pragma once

#include "kernels/byte_stream.hpp"
#include "kernels/domain.hpp"

#include <cstdint>

namespace rw {

inline constexpr std::uint32_t kDomainStateVersion = 1;

// Appends the state. Throws std::logic_error before finalize or after a failed step.
void writeDomainState(const Domain& d, ByteWriter& out);
// Overwrites d's state from the stream. d must be finalized from the same model and
// not failed. Throws StateFormatError (stream of another model or version, truncated,
// values out of range) naming what differs; after a throw d's state is partly
// overwritten (cases/checkpoint restores a backup then).
void readDomainState(Domain& d, ByteReader& in);

// CRC-32 over what the snapshot expects of the model: node count, reference positions,
// lumped masses, connectivity and spring ends.
std::uint32_t modelFingerprint(const Domain& d);

}  // namespace rw
