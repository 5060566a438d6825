// libFuzzer entry point of one target, chosen at compile time (RW_FUZZ_TARGET, a
// name of fuzz_targets.hpp). A broken contract aborts with what broke, so
// libFuzzer saves the input as a crash reproducer.
#include "tests/fuzz/fuzz_targets.hpp"

#include <cstdint>
#include <cstdio>
#include <cstdlib>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const rw::fuzz::Target target = rw::fuzz::find_target(RW_FUZZ_TARGET);
  if (!target) {
    std::fprintf(stderr, "unknown fuzz target %s\n", RW_FUZZ_TARGET);
    std::abort();
  }
  const std::string broken = target({reinterpret_cast<const char*>(data), size});
  if (!broken.empty()) {
    std::fprintf(stderr, "contract broken (%s): %s\n", RW_FUZZ_TARGET, broken.c_str());
    std::abort();
  }
  return 0;
}
