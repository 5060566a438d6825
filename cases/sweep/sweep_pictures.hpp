// The sweep's pictures (PNG, DIR/images): force against position overlaid
// for all speeds at each weld depth and for all depths at each speed (from
// the runs' history.csv); minimum force against speed per depth with the
// zero line; a contour map of the measured F_max over (D, V) with the fitted
// law's isolines dashed over the fitted speed range; the fitted law as a 3D
// surface with the runs as points. A picture that the data cannot support
// (no complete run, incomplete grid, no fit) is left out with a note.
// Inputs borrowed; the files and the returned list owned.
#pragma once

#include "cases/sweep/law_fit.hpp"
#include "cases/sweep/run_results.hpp"
#include "cases/sweep/sweep_runner.hpp"
#include "render/font.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace rw::sweep {

struct SweepPicture {
  std::string file;     // name inside the images folder, "force_depth_0.1mm.png"
  std::string caption;  // one line
};

struct SweepPictures {
  std::vector<SweepPicture> written;
  std::vector<std::string> notes;  // pictures left out, and why
};

inline constexpr int kSweepPlotWidth = 1000, kSweepPlotHeight = 700;

// runs[i] and results[i] describe the same run.
SweepPictures write_sweep_pictures(const std::vector<PlannedRun>& runs, const std::vector<RunResult>& results,
                                   const LawFit& fmax_fit, double fit_min_speed_kmh, double force_limit_kN,
                                   const std::filesystem::path& images_dir, Font& font);

}  // namespace rw::sweep
