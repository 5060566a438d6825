// The process pool and the sweep runner with a stand-in for `railweld run`
// (stand_in_run.sh): resume skips complete runs of the same case and redoes
// the others, a failing run is reported and the others go on, the child's
// command line, and the exit code of `railweld sweep`.
#include "cases/sweep/process_pool.hpp"
#include "cases/sweep/sweep_command.hpp"
#include "cases/sweep/sweep_runner.hpp"
#include "tests/sweep/synthetic_sweep.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <csignal>
#include <fstream>
#include <set>
#include <sstream>
#include <sys/wait.h>
#include <unistd.h>

namespace rw::sweep {
namespace {

namespace fs = std::filesystem;
using test::SyntheticRun;

std::string read(const fs::path& f) {
  std::ifstream in(f);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// The run ids in launches.log, in order.
std::vector<std::string> launches(const fs::path& templates) {
  std::vector<std::string> ids;
  std::ifstream in(templates / "launches.log");
  for (std::string line; std::getline(in, line);) ids.push_back(line.substr(0, line.find(' ')));
  return ids;
}

RunCommand stand_in(const fs::path& templates) {
  return {"/bin/sh", {RAILWELD_STAND_IN, templates.string()}};
}

ExecuteSettings settings(const fs::path& templates, int jobs = 2) {
  ExecuteSettings s;
  s.jobs = jobs;
  s.threads_per_run = 1;
  s.quiet = true;
  s.command = stand_in(templates);
  return s;
}

SyntheticRun complete_for(const PlannedRun& p) {
  SyntheticRun r;
  r.case_hash = p.case_hash;
  r.speed_kmh = p.speed_kmh;
  r.depth_mm = p.weld_depth_mm;
  return r;
}

void write_template(const fs::path& templates, const PlannedRun& p, const SyntheticRun& r) {
  std::ofstream(templates / (p.run.id + ".json")) << test::summary_json(r);
}

TEST(ProcessPool, RunsEveryJobAndReportsEachOutcome) {
  const fs::path dir = test::scratch_dir("pool");
  std::vector<ProcessJob> jobs;
  for (int code : {0, 3, 0, 0, 1})
    jobs.push_back({{"/bin/sh", "-c", "echo job; exit " + std::to_string(code)}, dir, dir / ("job" + std::to_string(jobs.size()) + ".log")});
  jobs.push_back({{"/no/such/program"}, dir, dir / "missing.log"});
  jobs.push_back({{"/bin/sh", "-c", "kill -9 $$"}, dir, dir / "killed.log"});
  std::size_t most_running = 0, last_done = 0;
  const auto out = run_process_pool(jobs, 2, [&](const PoolStatus& s) {
    most_running = std::max(most_running, s.running.size());
    EXPECT_GE(s.done, last_done);
    last_done = s.done;
  });
  ASSERT_EQ(out.size(), jobs.size());
  EXPECT_TRUE(out[0].ok());
  EXPECT_EQ(out[1].exit_code, 3);
  EXPECT_EQ(out[1].describe(), "exit code 3");
  EXPECT_TRUE(out[2].ok() && out[3].ok());
  EXPECT_EQ(out[4].exit_code, 1);
  EXPECT_FALSE(out[5].started);
  EXPECT_NE(out[5].describe().find("could not start: /no/such/program"), std::string::npos) << out[5].describe();
  EXPECT_EQ(out[6].signal, 9);
  EXPECT_NE(out[6].describe().find("signal 9"), std::string::npos);
  EXPECT_LE(most_running, 2u);
  EXPECT_EQ(last_done, jobs.size());
  EXPECT_EQ(read(dir / "job0.log"), "job\n");
  fs::remove_all(dir);
}

TEST(ProcessPool, ASignalStopsTheRunningJobsAndStartsNoMore) {
  const fs::path dir = test::scratch_dir("pool_signal");
  std::vector<ProcessJob> jobs;
  for (int i = 0; i < 4; ++i) jobs.push_back({{"/bin/sh", "-c", "exec sleep 60"}, dir, dir / "sleep.log"});
  bool raised = false, interrupted = false;
  const auto out = run_process_pool(
      jobs, 2,
      [&](const PoolStatus& s) {
        if (!raised && s.running.size() == 2) {
          raised = true;
          std::raise(SIGTERM);  // as if the user stopped the sweep
        }
      },
      &interrupted);
  EXPECT_TRUE(interrupted);
  EXPECT_EQ(out[0].signal, SIGTERM);
  EXPECT_EQ(out[1].signal, SIGTERM);
  EXPECT_TRUE(out[2].cancelled && !out[2].started);
  EXPECT_EQ(out[3].describe(), "not started (interrupted)");
  // The previous SIGTERM disposition (default) is back.
  struct sigaction now {};
  sigaction(SIGTERM, nullptr, &now);
  EXPECT_EQ(now.sa_handler, SIG_DFL);
  fs::remove_all(dir);
}

TEST(SweepRunner, ChildCommandLine) {
  const fs::path dir = test::scratch_dir("argv");
  const auto f = test::make_sweep(dir, {250, 300}, {0.1});
  ASSERT_EQ(f.plan.size(), 2u);
  EXPECT_EQ(f.plan[1].run.id, "speed_kmh=300__short_wave_depth_mm=0.1");
  EXPECT_EQ(f.plan[1].speed_kmh, 300.0);
  EXPECT_EQ(f.plan[1].weld_depth_mm, 0.1);
  const std::vector<std::string> argv = run_argv(f.sweep, f.plan[1], 3, RunCommand{});
  const std::vector<std::string> expected = {"/proc/self/exe", "run", RAILWELD_SOURCE_DIR "/cases/demo.toml", "--out",
                                             (fs::absolute(f.out) / f.plan[1].run.id).string(), "--threads", "3",
                                             "--quiet", "--set", "mesh.preset=\"coarse\"", "--set",
                                             "run.speed_kmh=300.0", "--set", "weld.short_wave_depth_mm=0.1"};
  EXPECT_EQ(argv, expected);
  EXPECT_NE(f.plan[0].case_hash, f.plan[1].case_hash);
  fs::remove_all(dir);
}

TEST(SweepRunner, ResumeSkipsCompleteRunsAndRedoesTheOthers) {
  const fs::path dir = test::scratch_dir("resume");
  const fs::path templates = dir / "templates";
  fs::create_directories(templates);
  const auto f = test::make_sweep(dir, {250, 300}, {0.1, 0.2});
  ASSERT_EQ(f.plan.size(), 4u);
  for (const PlannedRun& p : f.plan) write_template(templates, p, complete_for(p));
  // Run 0: complete, this case. Run 1: interrupted. Run 2: complete but another case. Run 3: nothing.
  test::write_run_folder(f.plan[0], complete_for(f.plan[0]));
  SyntheticRun interrupted = complete_for(f.plan[1]);
  interrupted.status = "interrupted";
  test::write_run_folder(f.plan[1], interrupted);
  SyntheticRun other = complete_for(f.plan[2]);
  other.case_hash = "0123456789abcdef";
  test::write_run_folder(f.plan[2], other);
  EXPECT_EQ(redo_reason(f.plan[0]), "");
  EXPECT_EQ(redo_reason(f.plan[1]), "status interrupted");
  EXPECT_NE(redo_reason(f.plan[2]).find("case hash 0123456789abcdef, expected " + f.plan[2].case_hash), std::string::npos);
  EXPECT_EQ(redo_reason(f.plan[3]), "no summary.json");

  const ExecuteReport first = execute_runs(f.sweep, f.plan, f.out, settings(templates));
  EXPECT_TRUE(first.failures.empty()) << first.failures.front();
  EXPECT_EQ(first.skipped, (std::vector<std::size_t>{0}));
  EXPECT_EQ(first.launched, (std::vector<std::size_t>{1, 2, 3}));
  const std::vector<std::string> ids = launches(templates);
  EXPECT_EQ(std::set<std::string>(ids.begin(), ids.end()),
            (std::set<std::string>{f.plan[1].run.id, f.plan[2].run.id, f.plan[3].run.id}));
  EXPECT_FALSE(fs::exists(f.plan[2].dir / "history.csv")) << "a redone run starts from an empty folder";
  EXPECT_TRUE(fs::exists(f.plan[0].dir / "history.csv")) << "a complete run is left alone";
  for (const PlannedRun& p : f.plan) EXPECT_EQ(redo_reason(p), "") << p.run.id;

  const ExecuteReport second = execute_runs(f.sweep, f.plan, f.out, settings(templates));
  EXPECT_EQ(second.skipped.size(), 4u);
  EXPECT_TRUE(second.launched.empty());
  EXPECT_EQ(launches(templates).size(), 3u) << "nothing relaunched";
  fs::remove_all(dir);
}

TEST(SweepRunner, AFailedRunIsReportedAndTheOthersGoOn) {
  const fs::path dir = test::scratch_dir("failure");
  const fs::path templates = dir / "templates";
  fs::create_directories(templates);
  const auto f = test::make_sweep(dir, {250, 300, 350}, {0.1});
  for (const PlannedRun& p : f.plan) write_template(templates, p, complete_for(p));
  std::ofstream(templates / (f.plan[0].run.id + ".exit")) << "1\n";  // fails first
  fs::remove(templates / (f.plan[2].run.id + ".json"));            // exits 0 without a summary
  const ExecuteReport r = execute_runs(f.sweep, f.plan, f.out, settings(templates, 1));
  EXPECT_EQ(r.launched.size(), 3u);
  ASSERT_EQ(r.failures.size(), 2u);
  EXPECT_EQ(r.failures[0].rfind(f.plan[0].run.id + ": exit code 1 (log ", 0), 0u) << r.failures[0];
  EXPECT_NE(r.failures[0].find("stand-in run " + f.plan[0].run.id + ": exit 1)"), std::string::npos) << r.failures[0];
  EXPECT_EQ(r.failures[1].rfind(f.plan[2].run.id + ": exit code 0 but no summary.json", 0), 0u) << r.failures[1];
  EXPECT_EQ(redo_reason(f.plan[1]), "") << "the run after the failed one still ran";
  EXPECT_EQ(launches(templates).size(), 3u);
  fs::remove_all(dir);
}

TEST(SweepCommand, ExitCodeOneWhenARunFailsAndResultsAreStillWritten) {
  const fs::path dir = test::scratch_dir("command");
  const fs::path templates = dir / "templates";
  fs::create_directories(templates);
  const auto f = test::make_sweep(dir, {250, 300}, {0.1});
  for (const PlannedRun& p : f.plan) write_template(templates, p, complete_for(p));
  std::ofstream(templates / (f.plan[1].run.id + ".exit")) << "2\n";
  SyntheticRun failed = complete_for(f.plan[1]);
  failed.status = "failed";
  write_template(templates, f.plan[1], failed);
  SweepCommandArgs args;
  args.out_dir = f.out;
  args.jobs = 2;
  args.quiet = true;
  EXPECT_EQ(sweep_command(f.sweep, f.runs, args, stand_in(templates)), 1);
  EXPECT_TRUE(fs::exists(f.out / "sweep.csv"));
  EXPECT_TRUE(fs::exists(f.out / "report.md"));
  // The threads of each run: given, or cores / jobs.
  std::ifstream log(templates / "launches.log");
  std::string line;
  std::getline(log, line);
  EXPECT_NE(line.find("--threads "), std::string::npos) << line;
  fs::remove(templates / (f.plan[1].run.id + ".exit"));
  write_template(templates, f.plan[1], complete_for(f.plan[1]));
  EXPECT_EQ(sweep_command(f.sweep, f.runs, args, stand_in(templates)), 0) << "the failed run is redone, alone";
  EXPECT_EQ(launches(templates).size(), 3u);
  fs::remove_all(dir);
}

// A sweep stopped (SIGTERM) while a run is in flight keeps the complete runs;
// run again, it redoes only the stopped run and the ones never started.
TEST(SweepCommand, StoppedMidwayThenResumedWithoutRedoingCompleteRuns) {
  const fs::path dir = test::scratch_dir("stop_resume");
  const fs::path templates = dir / "templates";
  fs::create_directories(templates);
  const auto f = test::make_sweep(dir, {250, 300, 350}, {0.1});
  for (const PlannedRun& p : f.plan) write_template(templates, p, complete_for(p));
  std::ofstream(templates / (f.plan[1].run.id + ".hang")) << "";
  SweepCommandArgs args;
  args.out_dir = f.out;
  args.jobs = 1;
  args.quiet = true;
  const pid_t sweep = fork();
  ASSERT_GE(sweep, 0);
  if (sweep == 0) _exit(sweep_command(f.sweep, f.runs, args, stand_in(templates)));
  // Wait until run 1 is in flight (it logs its launch, then hangs), then stop the sweep.
  bool in_flight = false;
  for (int i = 0; i < 3000 && !in_flight; ++i) {
    const std::vector<std::string> ids = launches(templates);
    in_flight = ids.size() == 2 && ids[1] == f.plan[1].run.id;
    if (!in_flight) usleep(10000);
  }
  EXPECT_TRUE(in_flight) << "run 1 never started";
  kill(sweep, SIGTERM);
  int status = 0;
  ASSERT_EQ(waitpid(sweep, &status, 0), sweep);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 1);
  EXPECT_EQ(redo_reason(f.plan[0]), "");
  EXPECT_EQ(redo_reason(f.plan[1]), "no summary.json");
  EXPECT_EQ(redo_reason(f.plan[2]), "no summary.json");
  EXPECT_TRUE(fs::exists(f.out / "report.md")) << "the results of the complete runs are written";

  fs::remove(templates / (f.plan[1].run.id + ".hang"));
  EXPECT_EQ(sweep_command(f.sweep, f.runs, args, stand_in(templates)), 0);
  const std::vector<std::string> ids = launches(templates);
  EXPECT_EQ(ids, (std::vector<std::string>{f.plan[0].run.id, f.plan[1].run.id, f.plan[1].run.id, f.plan[2].run.id}));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace rw::sweep
