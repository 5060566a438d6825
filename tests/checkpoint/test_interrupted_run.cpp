// The loop of README.md at the Domain + contact level: SIGINT raised in-process at a
// random step; the loop finishes that step, checkpoints through the store and stops
// with exit code 130; a freshly built model resumes from the store and steps on to the
// end; its state equals the uninterrupted run's bit for bit (the reference).
#include "cases/checkpoint/checkpoint_file.hpp"
#include "cases/checkpoint/interrupt.hpp"
#include "cases/checkpoint/solver_snapshot.hpp"
#include "tests/checkpoint/restart_model.hpp"
#include "tests/checkpoint/temp_dir.hpp"

#include <gtest/gtest.h>

#include <csignal>
#include <random>

namespace rw {
namespace {

constexpr int kSteps = 120;
constexpr std::uint64_t kHash = 42;

std::vector<std::byte> capture(const test::RestartModel& m) {
  const ContactInterface* c = m.contact.get();
  return captureSolver(m.d, std::span<const ContactInterface* const>(&c, 1));
}

// Steps to kSteps (checkpointing every 25 steps); stops after the step in which a
// signal arrives, returning the exit code (0 when it ran to the end).
int runLoop(test::RestartModel& m, CheckpointStore& store, int raise_at) {
  InterruptGuard guard;
  while (m.d.cycle() < kSteps) {
    if (m.d.cycle() == raise_at) std::raise(SIGINT);  // the flag is up during that step, as after a Ctrl-C in it
    EXPECT_TRUE(m.d.step().ok());
    if (m.d.cycle() % 25 == 0 || interruptRequested()) store.write(m.d.cycle(), m.d.time(), capture(m), {});
    if (interruptRequested()) return interruptExitCode();
  }
  return 0;
}

TEST(InterruptedRun, ResumesBitForBit) {
  test::RestartModel reference;
  while (reference.d.cycle() < kSteps) ASSERT_TRUE(reference.d.step().ok());
  std::mt19937 rng(20261214);
  for (int trial = 0; trial < 3; ++trial) {
    const int raise_at = std::uniform_int_distribution<int>(1, kSteps - 2)(rng);
    SCOPED_TRACE("SIGINT during step " + std::to_string(raise_at));
    test::TempDir tmp;
    CheckpointStore store(tmp.path, kHash);
    {
      test::RestartModel first;
      EXPECT_EQ(runLoop(first, store, raise_at), 130);
      EXPECT_EQ(first.d.cycle(), raise_at + 1);
    }
    test::RestartModel resumed;
    ContactInterface* c = resumed.contact.get();
    std::vector<std::string> refusals;
    const auto ck = store.readNewest(refusals, [&](const Checkpoint& k) {
      restoreSolver(resumed.d, std::span<ContactInterface* const>(&c, 1), k.solver);
    });
    ASSERT_TRUE(ck.has_value());
    EXPECT_TRUE(refusals.empty());
    EXPECT_EQ(ck->header.step, raise_at + 1);
    EXPECT_EQ(runLoop(resumed, store, -1), 0);
    EXPECT_EQ(capture(resumed), capture(reference));
  }
}

}  // namespace
}  // namespace rw
