// Exact snapshot of a ContactInterface's evolving state, for checkpoint and restart
// (the companion of kernels/state_io.hpp): an interface built over the same surfaces
// and parameters, given the state read back, takes the same next steps bit for bit,
// its next candidate search included.
// Written: the schedule (started, t of the last call, searches so far, steps and the
// displacement bound since the last search, the deepest penetration that enters the
// search criterion), the critical step, every ContactOutput field (friction
// dissipation is cumulative), and per direction the candidate lists of the last
// search (positions at that search cannot be recomputed later), the slaves near the
// master, the stored tangential forces and their energies, the last evaluation of
// each slave (active, triangle, weights, gap, normal, forces) and the stick energy
// released but not yet booked. Not written: the surfaces (derived from the model,
// checked by counts and the search radius) and Embree's BVH (rebuilt or refitted at
// every search before it is queried; results do not depend on it, contact_search.hpp).
// Bump kContactStateVersion when the layout changes.
#pragma once

#include "kernels/byte_stream.hpp"
#include "kernels/contact/contact_interface.hpp"

#include <cstdint>

namespace rw {

inline constexpr std::uint32_t kContactStateVersion = 1;

void writeContactState(const ContactInterface& c, ByteWriter& out);
// Throws StateFormatError when the stream is of another interface (surface sizes,
// directions, radius), truncated, or holds an index out of range; c's state is then
// partly overwritten.
void readContactState(ContactInterface& c, ByteReader& in);

}  // namespace rw
