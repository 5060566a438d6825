// Interruption: a first SIGINT / SIGTERM raised in-process only sets the flag (the
// process carries on), with exit code 128 + signal (130, 143); a second one exits at
// once with that code; the guard's end restores the previous handler.
#include "cases/checkpoint/interrupt.hpp"

#include <gtest/gtest.h>

#include <csignal>

namespace rw {
namespace {

TEST(Interrupt, FirstSignalSetsTheFlag) {
  {
    InterruptGuard guard;
    EXPECT_FALSE(interruptRequested());
    std::raise(SIGINT);
    EXPECT_TRUE(interruptRequested());
    EXPECT_EQ(interruptSignal(), SIGINT);
    EXPECT_EQ(interruptExitCode(), 130);
  }
  EXPECT_FALSE(interruptRequested());
  {
    InterruptGuard guard;
    std::raise(SIGTERM);
    EXPECT_EQ(interruptExitCode(), 143);
  }
}

TEST(Interrupt, OneGuardAtATime) {
  InterruptGuard guard;
  EXPECT_THROW(InterruptGuard(), std::logic_error);
}

TEST(InterruptDeathTest, SecondSignalExitsAtOnce) {
  EXPECT_EXIT(
      {
        InterruptGuard guard;
        std::raise(SIGINT);
        std::raise(SIGINT);
        std::_Exit(0);  // not reached
      },
      ::testing::ExitedWithCode(130), "interrupted");
}

TEST(InterruptDeathTest, PreviousHandlerIsBackAfterTheGuard) {
  EXPECT_EXIT(
      {
        { InterruptGuard guard; }
        std::raise(SIGTERM);
        std::_Exit(0);
      },
      ::testing::KilledBySignal(SIGTERM), "");
}

}  // namespace
}  // namespace rw
