// `railweld run --resume` against an uninterrupted run, end to end on a short coarse
// pass (3 cm of rolling, checkpoints every 40 steps): (a) the run straight through;
// (b) the same run as a child process, SIGINT after the first checkpoint plus a random
// delay, exit 130 with a checkpoint and summary status "interrupted", then --resume;
// (c) a copy of (b)'s interrupted folder whose newest checkpoint has one byte flipped:
// --resume refuses it (one line naming the file) and continues from the previous one.
// The reference is (a): history.csv byte for byte, summary.json byte for byte except
// the wall-clock figures run.wall_time_s, run.wall_s and run.element_updates_per_s
// (wall time differs between any two runs; resumed runs add the sessions' times).
#include "run_fixture.hpp"

#include <gtest/gtest.h>

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <random>
#include <regex>
#include <thread>

namespace {

namespace fs = std::filesystem;
using rw::test::railweld;
using rw::test::read_text;
using rw::test::test_dir;

std::string run_args(const fs::path& out) {
  return "run " RAILWELD_SOURCE_DIR "/cases/demo.toml " + std::string(rw::test::kShortRun) +
         " --set run.start_x_m=-0.5 --set run.end_x_m=-0.47 --set output.fields=false --set run.settle_tolerance=0.3"
         " --set run.checkpoint_every_steps=40 --set run.checkpoint_every_minutes=0 --threads 1 --out " +
         out.string();
}

std::string without_wall_time(const std::string& summary) {
  static const std::regex wall("\"(wall_time_s|wall_s|element_updates_per_s)\": [^,}]+");
  return std::regex_replace(summary, wall, "\"$1\": -");
}

std::vector<fs::path> checkpoints(const fs::path& dir) {
  std::vector<fs::path> f;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir / "checkpoints", ec))
    if (e.path().extension() == ".rwck") f.push_back(e.path());
  std::sort(f.begin(), f.end());
  return f;
}

// Starts the run as a child (exec'd through the shell: the signal reaches railweld),
// waits for its first checkpoint, then a random 0-150 ms, sends SIGINT; its exit code.
int run_and_interrupt(const fs::path& out) {
  fs::create_directories(out.parent_path());
  const std::string cmd = "exec " RAILWELD_BIN " " + run_args(out) + " > " + out.string() + ".log 2>&1";
  const pid_t pid = fork();
  if (pid == 0) {
    execl("/bin/sh", "sh", "-c", cmd.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  std::random_device rd;
  const int delay_ms = std::uniform_int_distribution<int>(0, 150)(rd);
  int status = 0;
  for (;;) {
    if (waitpid(pid, &status, WNOHANG) == pid) {
      ADD_FAILURE() << "the run ended before its first checkpoint";
      return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    }
    if (!checkpoints(out).empty()) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(delay_ms));
  kill(pid, SIGINT);
  waitpid(pid, &status, 0);
  std::printf("SIGINT %d ms after the first checkpoint\n", delay_ms);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

void expect_same_results(const fs::path& ref, const fs::path& run) {
  const std::string h = read_text(ref / "history.csv");
  EXPECT_GT(h.size(), 500u);
  EXPECT_TRUE(h == read_text(run / "history.csv")) << run << ": history.csv differs from the uninterrupted run";
  const std::string s = without_wall_time(read_text(ref / "summary.json"));
  EXPECT_NE(s.find("\"complete\""), std::string::npos);
  EXPECT_TRUE(s == without_wall_time(read_text(run / "summary.json")))
      << run << ": summary.json differs from the uninterrupted run (wall-time fields aside)";
}

TEST(Restart, InterruptedAndResumedRunsEqualTheUninterruptedOne) {
  const fs::path ref = test_dir("restart_ref"), cut = test_dir("restart_cut"), bad = test_dir("restart_bad");
  ASSERT_EQ(railweld(run_args(ref), ref.string() + ".log"), 0) << read_text(ref.string() + ".log");

  // (b) interrupted, then resumed.
  ASSERT_EQ(run_and_interrupt(cut), 130) << read_text(cut.string() + ".log");
  const std::string log = read_text(cut.string() + ".log");
  EXPECT_NE(log.find("interrupted by signal 2"), std::string::npos) << log;
  EXPECT_NE(read_text(cut / "summary.json").find("\"interrupted\""), std::string::npos);
  const std::vector<fs::path> saved = checkpoints(cut);
  ASSERT_GE(saved.size(), 2u) << "the periodic checkpoint and the interrupt's";
  fs::copy(cut, bad, fs::copy_options::recursive);
  ASSERT_EQ(railweld(run_args(cut) + " --resume", cut.string() + ".resume.log"), 0)
      << read_text(cut.string() + ".resume.log");
  expect_same_results(ref, cut);

  // (c) the newest checkpoint with one payload byte flipped.
  const fs::path newest = bad / "checkpoints" / saved.back().filename();
  {
    std::fstream f(newest, std::ios::in | std::ios::out | std::ios::binary);
    f.seekg(200);
    char c = 0;
    f.get(c);
    f.seekp(200);
    f.put(static_cast<char>(c ^ 0x10));
  }
  ASSERT_EQ(railweld(run_args(bad) + " --resume", bad.string() + ".resume.log"), 0)
      << read_text(bad.string() + ".resume.log");
  const std::string resumed = read_text(bad.string() + ".resume.log");
  EXPECT_NE(resumed.find(newest.filename().string()), std::string::npos) << resumed;
  EXPECT_NE(resumed.find("refused"), std::string::npos) << resumed;
  expect_same_results(ref, bad);
}

// --resume on a folder without checkpoints: one line, exit 2.
TEST(Restart, ResumeWithoutCheckpointIsRefused) {
  const fs::path out = test_dir("restart_none");
  EXPECT_EQ(railweld(run_args(out) + " --resume", out.string() + ".log"), 2);
  EXPECT_NE(read_text(out.string() + ".log").find("no valid checkpoint"), std::string::npos)
      << read_text(out.string() + ".log");
}

}  // namespace
