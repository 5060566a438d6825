// The figures of one sweep run, read from its summary.json (the run-folder
// contract of `railweld run`), and sweep.csv, one row per run. A run that has
// no readable summary, or whose summary is not "complete", keeps its speed
// and depth (from the expanded case) and no figures. Owned values.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace rw::sweep {

struct StressPeak {
  std::optional<double> MPa;
  std::string body;                 // "rail", "wheel", "weld", "slab" or ""
  std::optional<double> x_m, depth_mm;
};

struct RunResult {
  std::string id;                   // run id (its folder name)
  std::string status = "missing";   // summary status, or "missing" / "unreadable"
  std::string failure;              // one line when not complete
  double speed_kmh = 0;             // V
  double weld_depth_mm = 0;         // D (delta2)
  std::optional<double> static_load_kN, P1_kN, P1_x_m, P2_kN, P2_x_m;
  std::optional<double> max_kN, max_x_m, min_kN, min_x_m;
  std::optional<bool> contact_lost;
  std::optional<double> contact_loss_length_m, contact_loss_first_x_m;
  StressPeak von_mises[3];          // before, during, after the weld
  StressPeak residual;              // after the pass, near the weld
  std::optional<double> weld_plastic_strain_max, wall_time_s;

  bool complete() const { return status == "complete"; }
};

inline constexpr const char* kStressWindows[3] = {"before", "during", "after"};

// Reads dir/summary.json; speed and depth come from the summary when it has
// them, else stay as given. Never throws: problems go into status/failure.
RunResult read_run_result(const std::string& id, const std::filesystem::path& summary_file, double speed_kmh,
                          double weld_depth_mm);

// The whole table, header row with units, empty fields for absent figures.
std::string sweep_csv(const std::vector<RunResult>& runs);

}  // namespace rw::sweep
