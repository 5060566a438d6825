#include "cases/checkpoint/solver_snapshot.hpp"

#include "kernels/contact/contact_state_io.hpp"
#include "kernels/state_io.hpp"

#include <string>

namespace rw {

namespace {

void readAll(Domain& d, std::span<ContactInterface* const> contacts, std::span<const std::byte> bytes) {
  ByteReader in(bytes);
  readDomainState(d, in);
  for (ContactInterface* c : contacts) readContactState(*c, in);
  if (in.remaining() != 0)
    throw StateFormatError("snapshot: " + std::to_string(in.remaining()) +
                           " bytes after the last contact interface (a model with more interfaces?)");
}

}  // namespace

std::vector<std::byte> captureSolver(const Domain& d, std::span<const ContactInterface* const> contacts) {
  ByteWriter out;
  writeDomainState(d, out);
  for (const ContactInterface* c : contacts) writeContactState(*c, out);
  return out.take();
}

void restoreSolver(Domain& d, std::span<ContactInterface* const> contacts, std::span<const std::byte> bytes) {
  std::vector<const ContactInterface*> cs(contacts.begin(), contacts.end());
  const std::vector<std::byte> backup = captureSolver(d, cs);
  try {
    readAll(d, contacts, bytes);
  } catch (const StateFormatError&) {
    readAll(d, contacts, backup);
    throw;
  }
}

}  // namespace rw
