// Test fixtures for the sweep: a scratch folder per test, a sweep file over
// cases/demo.toml (coarse mesh) with a given grid, and hand-made run folders
// (summary.json in the run-folder contract, history.csv with a bump at the
// weld) whose figures the test chooses.
#pragma once

#include "cases/config/sweep.hpp"
#include "cases/sweep/sweep_runner.hpp"

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace rw::sweep::test {

// A fresh, empty folder under the temp directory, per process and name.
std::filesystem::path scratch_dir(const std::string& name);

// Writes dir/sweep.toml over demo.toml with the given speeds and depths, loads
// and expands it; the runs go to dir/out. Fails the test (ADD_FAILURE) on errors.
struct SweepFixture {
  SweepConfig sweep;
  std::vector<SweepRun> runs;
  std::vector<PlannedRun> plan;
  std::filesystem::path out;
};
SweepFixture make_sweep(const std::filesystem::path& dir, const std::vector<double>& speeds_kmh,
                        const std::vector<double>& depths_mm, const std::string& extra_toml = "");

struct SyntheticRun {
  std::string status = "complete";
  std::string case_hash;
  double speed_kmh = 300, depth_mm = 0.2;
  double max_kN = 150, min_kN = 40;
  std::optional<double> p2_kN = 120.0;
  bool contact_lost = false;
  double loss_length_m = 0;
};

std::string summary_json(const SyntheticRun& r);

// Writes run.dir/summary.json and a history.csv (x from -0.5 to 0.5 m, the
// static load away from the weld, a bump up to max_kN at x = 0.01 m and a dip
// to min_kN at x = 0.05 m).
void write_run_folder(const PlannedRun& run, const SyntheticRun& r);

}  // namespace rw::sweep::test
