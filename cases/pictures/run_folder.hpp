// A run folder opened for drawing (the files of run_layout.hpp): the resolved
// case, the force history, the force peaks of the summary and the list of
// field outputs with the wheel position of each. Owning value types.
// Every problem is a RunFolderError with one line naming the file and what
// is wrong or missing ("RUN_DIR/history.csv: no column Fz_N (columns: ...)").
#pragma once

#include "cases/config/case_config.hpp"

#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace rw::pictures {

struct RunFolderError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct History {
  std::vector<double> t_s, x_m, fz_N;  // one entry per row, in file order
};

// Reads the columns kHistoryTime, kHistoryPosition, kHistoryVerticalForce by
// header name; other columns are ignored. At least one row; t not decreasing.
History read_history(const std::filesystem::path& file);

// Wheel position at time t: linear in the history rows, clamped to the first/last row.
double position_at(const History& h, double t_s);

struct SummaryPeak {
  std::string label;  // "P1", "P2", "min"
  double x_m = 0;
  double force_N = 0;
};

// The peaks of run_layout.hpp's kSummaryPeaks that are not null.
std::vector<SummaryPeak> read_summary_peaks(const std::filesystem::path& file);

struct FieldOutput {
  double time_s = 0;
  double x_m = 0;  // wheel position (history at time_s)
  std::filesystem::path file;
};

struct RunFolder {
  std::filesystem::path dir;
  CaseConfig config;
  History history;
  std::vector<SummaryPeak> peaks;
  std::vector<FieldOutput> fields;  // in the .pvd's order (time increasing)
};

// Opens dir: every file must be present (the field files too); `config`
// replaces dir/case.toml (the run driver passes the case it ran), and with
// its output.fields = false no field outputs are read (fields stays empty).
RunFolder open_run_folder(const std::filesystem::path& dir, const std::optional<CaseConfig>& config = std::nullopt);

// Index of the field output nearest to x (the first of equals), or nullopt
// when x lies outside [first x - h, last x + h], h = half the mean spacing
// of the outputs (0 for a single output).
std::optional<std::size_t> nearest_field(const std::vector<FieldOutput>& fields, double x_m);

}  // namespace rw::pictures
