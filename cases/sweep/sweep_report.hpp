// The sweep's results written into DIR: sweep.csv, fit.json, the pictures,
// report.md and report.html — from the runs' summaries, whatever state they
// are in (incomplete runs are listed, not hidden). The F_max fit and the P2
// fit use the complete runs at V >= fit.min_speed_kmh. Inputs borrowed.
#pragma once

#include "cases/config/sweep.hpp"
#include "cases/sweep/grinding.hpp"
#include "cases/sweep/law_fit.hpp"
#include "cases/sweep/run_results.hpp"
#include "cases/sweep/sweep_pictures.hpp"
#include "cases/sweep/sweep_runner.hpp"
#include "render/font.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace rw::sweep {

inline constexpr const char* kSweepCsv = "sweep.csv";
inline constexpr const char* kFitJson = "fit.json";
inline constexpr const char* kReportMd = "report.md";
inline constexpr const char* kReportHtml = "report.html";

struct SweepResults {
  std::vector<RunResult> runs;              // plan order
  LawFit fmax, p2;
  std::vector<GrindingVerdict> grinding;
  SweepPictures pictures;
};

// The complete runs at V >= min_speed with the figure `quantity` ("F_max": force.max_kN, "P2": P2_kN).
std::vector<FitPoint> fit_points(const std::vector<RunResult>& runs, const std::string& quantity, double min_speed_kmh);

// Reads the summaries, fits, decides, draws and writes every file. Throws
// std::runtime_error naming a file that cannot be written.
SweepResults write_sweep_results(const SweepConfig& sweep, const std::vector<PlannedRun>& plan,
                                 const std::filesystem::path& out_dir, Font& font);

}  // namespace rw::sweep
