// Sweep files (railweld sweep): a base case, fixed overrides, a grid of case
// keys and the study settings, parsed, validated and expanded into runs.
//
//   [sweep]    base_case = "demo.toml"                 (relative to the sweep file)
//   [set]      "mesh.preset" = "medium"                (every run; any case key)
//   [grid]     "run.speed_kmh" = [200, 250, 300]       (a list, or a range:)
//              "weld.short_wave_depth_mm" = { from = 0.1, to = 0.3, step = 0.1 }
//   [fit]      min_speed_kmh = 250
//   [grinding] bands_kmh = [[200, 250], [250, 350]]    force_limit_kN = 170
//
// Every grid or [set] value is checked against the case schema where it is
// written; each expanded run is then loaded with the base case (check_sweep_runs).
// Errors are one line each, "FILE:LINE: section.key: what is wrong (expected ...)".
#pragma once

#include "cases/config/case_loader.hpp"

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace rw {

struct SweepAxis {
  std::string key;                  // case key, "run.speed_kmh"
  std::vector<std::string> values;  // TOML literals, grid order
  std::vector<std::string> labels;  // the same values as run-id text ("300", "0.1", "standard")
  std::string origin;               // "sweep.toml:7"
};

struct SweepRun {
  std::string id;                   // stable folder name: "speed_kmh=300__short_wave_depth_mm=0.1"
  std::vector<Override> overrides;  // [set] then one per axis
};

struct GrindingBand {
  double from_kmh = 0.0;
  double to_kmh = 0.0;
};

struct SweepConfig {
  std::filesystem::path file;       // the sweep file as given
  std::filesystem::path base_case;  // relative to the working directory (or absolute)
  std::vector<Override> fixed;      // [set]
  std::vector<SweepAxis> axes;      // [grid], in file order; the first varies slowest
  double fit_min_speed_kmh = 250.0;  // fit F_max over runs at or above this speed
  std::vector<GrindingBand> grinding_bands_kmh = {{200.0, 250.0}, {250.0, 350.0}};
  // Peak wheel/rail vertical force allowed by the grinding rule. 170 kN is the
  // wheel/rail vertical force limit of Chinese high-speed dynamic acceptance
  // (TB 10761-2013), as usually quoted; Network Rail acts on impacts > 200 kN.
  double force_limit_kN = 170.0;
};

struct SweepLoad {
  SweepConfig sweep;
  std::vector<std::string> errors;
  bool ok() const { return errors.empty(); }
};

SweepLoad load_sweep(const std::filesystem::path& file);

// The same on the file's text: `file` names the sweep in errors, base_case is relative to its folder.
SweepLoad load_sweep_text(std::string_view toml, const std::filesystem::path& file);

// The keys a sweep file may hold besides the case keys under [set] and [grid]
// (the parser's list of known keys; cases/README.md documents each).
const std::vector<std::string>& sweep_file_keys();

// The runs in grid order (row-major over the axes). Ids depend only on the
// axis keys and values, so a run keeps its id when the grid grows.
std::vector<SweepRun> expand_sweep(const SweepConfig& sweep);

// Loads the base case with [set], then every run; errors (and, into `notes`
// when given, the loader's notes) of a run end in "(run ID)".
std::vector<std::string> check_sweep_runs(const SweepConfig& sweep, const std::vector<SweepRun>& runs,
                                          std::vector<std::string>* notes = nullptr);

}  // namespace rw
