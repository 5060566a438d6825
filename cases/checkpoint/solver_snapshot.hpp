// The solver part of a checkpoint: a Domain's state then each contact interface's,
// in the order given (kernels/state_io.hpp, kernels/contact/contact_state_io.hpp).
// The run driver's use:
//   store.write(d.cycle(), d.time(), captureSolver(d, contacts), user_bytes);
//   auto c = store.readNewest(refusals, [&](const Checkpoint& c) { restoreSolver(d, contacts, c.solver); });
// with d and contacts freshly built from the case (finalized, penetration scanned).
// Borrowed models; the returned bytes are owned by the caller.
#pragma once

#include "kernels/contact/contact_interface.hpp"
#include "kernels/domain.hpp"

#include <cstddef>
#include <span>
#include <vector>

namespace rw {

std::vector<std::byte> captureSolver(const Domain& d, std::span<const ContactInterface* const> contacts);

// All or nothing: when the bytes do not fit the model (StateFormatError: another model,
// truncated, trailing bytes), the model is put back as it was before the call and the
// error is rethrown.
void restoreSolver(Domain& d, std::span<ContactInterface* const> contacts, std::span<const std::byte> bytes);

}  // namespace rw
