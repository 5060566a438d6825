#include "tests/sweep/synthetic_sweep.hpp"

#include "cases/sweep/json_text.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <fstream>

namespace rw::sweep::test {

namespace fs = std::filesystem;

fs::path scratch_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("railweld_sweep_" + std::to_string(::getpid()) + "_" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

namespace {

std::string list(const std::vector<double>& v) {
  std::string s = "[";
  for (std::size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + json_number(v[i]);
  return s + "]";
}

}  // namespace

SweepFixture make_sweep(const fs::path& dir, const std::vector<double>& speeds, const std::vector<double>& depths,
                        const std::string& extra) {
  const fs::path file = dir / "sweep.toml";
  std::ofstream(file) << "[sweep]\nbase_case = \"" RAILWELD_SOURCE_DIR "/cases/demo.toml\"\n\n[set]\n"
                      << "\"mesh.preset\" = \"coarse\"\n\n[grid]\n\"run.speed_kmh\" = " << list(speeds)
                      << "\n\"weld.short_wave_depth_mm\" = " << list(depths) << "\n"
                      << extra;
  SweepFixture f;
  const SweepLoad load = load_sweep(file);
  for (const std::string& e : load.errors) ADD_FAILURE() << e;
  f.sweep = load.sweep;
  f.runs = expand_sweep(f.sweep);
  f.out = dir / "out";
  f.plan = plan_runs(f.sweep, f.runs, f.out);
  return f;
}

std::string summary_json(const SyntheticRun& r) {
  const std::string n = json_number(r.speed_kmh);
  return "{\n  \"format\": \"railweld-summary-1\",\n  \"railweld_version\": \"0.1.0\",\n  \"case_name\": \"demo\",\n"
         "  \"case_hash\": " + json_string(r.case_hash) + ",\n  \"status\": " + json_string(r.status) +
         ",\n  \"failure\": " + (r.status == "complete" ? "null" : "\"stopped\"") + ",\n  \"speed_kmh\": " + n +
         ",\n  \"weld_depth_mm\": " + json_number(r.depth_mm) +
         ",\n  \"static_wheel_load_kN\": 72.1,\n  \"P1_kN\": " + json_number(r.max_kN) + ",\n  \"P1_x_m\": 0.01" +
         ",\n  \"P2_kN\": " + json_number(r.p2_kN) + ",\n  \"P2_x_m\": 0.03" +
         ",\n  \"force\": {\"max_kN\": " + json_number(r.max_kN) + ", \"max_x_m\": 0.01, \"min_kN\": " +
         json_number(r.min_kN) + ", \"min_x_m\": 0.05, \"mean_before_kN\": 72.1},\n  \"contact_loss\": {\"lost\": " +
         (r.contact_lost ? "true" : "false") + ", \"length_m\": " + json_number(r.loss_length_m) +
         ", \"first_x_m\": " + (r.contact_lost ? "0.05" : "null") +
         "},\n  \"von_mises\": {\n    \"before\": {\"max_MPa\": 300, \"body\": \"rail\", \"x_m\": -0.2, \"y_m\": 0, "
         "\"depth_mm\": 4.1},\n    \"during\": {\"max_MPa\": 420, \"body\": \"weld\", \"x_m\": 0.01, \"y_m\": 0, "
         "\"depth_mm\": 3.5},\n    \"after\": {\"max_MPa\": 310, \"body\": \"rail\", \"x_m\": 0.2, \"y_m\": 0, "
         "\"depth_mm\": 4.0}},\n  \"residual\": {\"max_von_mises_MPa\": 12.5, \"body\": \"weld\", \"x_m\": 0.0, "
         "\"depth_mm\": 2.0},\n  \"weld_plastic_strain_max\": 0.0,\n  \"settling\": {\"converged\": true, "
         "\"steps\": 100, \"residual_ratio\": 1e-4, \"wheel_load_kN\": 72.1},\n  \"run\": {\"steps\": 1000, "
         "\"dt_s\": 1e-7, \"wall_time_s\": 12.0, \"threads\": 1, \"elements\": 1000, \"nodes\": 1500},\n  \"energy\": "
         "{\"max_residual_ratio\": 0.001}\n}\n";
}

void write_run_folder(const PlannedRun& run, const SyntheticRun& r) {
  fs::create_directories(run.dir);
  std::ofstream(run.dir / "summary.json") << summary_json(r);
  std::ofstream h(run.dir / "history.csv");
  h << "t_s,x_m,Fz_N\n";
  const double v = r.speed_kmh / 3.6, f0 = 72.1;
  for (int i = 0; i <= 200; ++i) {
    const double x = -0.5 + i * 0.005;
    const double bump = (r.max_kN - f0) * std::exp(-std::pow((x - 0.01) / 0.01, 2));
    const double dip = (r.min_kN - f0) * std::exp(-std::pow((x - 0.05) / 0.01, 2));
    h << (x + 0.5) / v << "," << x << "," << (f0 + bump + dip) * 1e3 << "\n";
  }
}

}  // namespace rw::sweep::test
