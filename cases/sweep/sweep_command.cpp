#include "cases/sweep/sweep_command.hpp"

#include "cases/sweep/sweep_report.hpp"
#include "render/font.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <sched.h>

namespace rw::sweep {

namespace {

int cores() {
  cpu_set_t set;
  CPU_ZERO(&set);
  if (sched_getaffinity(0, sizeof set, &set) == 0) return std::max(1, CPU_COUNT(&set));
  return 1;
}

}  // namespace

int sweep_command(const SweepConfig& sweep, const std::vector<SweepRun>& runs, const SweepCommandArgs& args,
                  const RunCommand& command) {
  const auto t0 = std::chrono::steady_clock::now();
  std::vector<PlannedRun> plan;
  try {
    plan = plan_runs(sweep, runs, args.out_dir);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "railweld sweep: %s\n", e.what());
    return 1;
  }
  const auto to_do = static_cast<int>(std::count_if(plan.begin(), plan.end(), [](const PlannedRun& p) {
    return !redo_reason(p).empty();
  }));
  ExecuteSettings settings;
  settings.jobs = std::max(1, std::min(args.jobs.value_or(cores()), std::max(1, to_do)));
  settings.threads_per_run = args.threads_per_run.value_or(std::max(1, cores() / settings.jobs));
  settings.quiet = args.quiet;
  settings.command = command;
  if (!args.quiet)
    std::fprintf(stderr, "sweep: %zu runs, %d to do, %d at a time with %d thread%s each, into %s\n", plan.size(), to_do,
                 settings.jobs, settings.threads_per_run, settings.threads_per_run == 1 ? "" : "s",
                 args.out_dir.string().c_str());
  const ExecuteReport report = execute_runs(sweep, plan, args.out_dir, settings);
  int rc = report.failures.empty() ? 0 : 1;
  for (const std::string& f : report.failures) std::fprintf(stderr, "railweld sweep: run failed: %s\n", f.c_str());
  if (report.interrupted)
    std::fprintf(stderr, "railweld sweep: interrupted; the runs in flight were stopped, complete runs are kept "
                         "(run the sweep again to resume)\n");
  try {
    Font font = Font::load_default();
    const SweepResults results = write_sweep_results(sweep, plan, args.out_dir, font);
    for (const std::string& n : results.pictures.notes) std::fprintf(stderr, "railweld sweep: %s\n", n.c_str());
    if (!args.quiet) {
      for (const GrindingVerdict& v : results.grinding) std::fprintf(stderr, "%s\n", v.sentence.c_str());
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "railweld sweep: results not written: %s\n", e.what());
    rc = 1;
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::fprintf(stderr, "railweld sweep: %zu complete already, %zu run, %zu failed, %.1f s; results in %s\n",
               report.skipped.size(), report.launched.size(), report.failures.size(), wall,
               (args.out_dir / "report.md").string().c_str());
  return rc;
}

}  // namespace rw::sweep
