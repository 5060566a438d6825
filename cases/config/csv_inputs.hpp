// Reading the CSV files a case refers to: cross-section profiles (y_m, z_m)
// and measured weld profiles (x_m, z_mm). Format: comma-separated numbers, one
// point per line; blank lines and lines starting with '#' are skipped; the
// first other line may be a header (its first field not a number).
// Errors are one line each: "DISPLAY:LINE: KEY: what is wrong (expected ...)",
// DISPLAY being the path as shown to the user. The readers fill `points` only
// when the whole file is valid.
#pragma once

#include "cases/config/case_config.hpp"

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace rw {

struct CsvReadResult {
  bool opened = false;
  std::string open_error;           // why the file could not be read (when !opened)
  std::vector<std::string> errors;  // content errors, one line each
  bool ok() const { return opened && errors.empty(); }
};

CsvReadResult read_profile_csv(const std::filesystem::path& file, const std::string& display, const std::string& key,
                               std::vector<ProfilePoint>& points);

// Checks besides the format: at least 3 points, x strictly increasing,
// |z| <= 5 mm, z within 0.01 mm of 0 at both ends, not all zero.
CsvReadResult read_weld_csv(const std::filesystem::path& file, const std::string& display, const std::string& key,
                            std::vector<WeldPoint>& points);

// The same checks on a file's text (always `opened`), for tests and fuzzing.
CsvReadResult parse_profile_csv(std::string_view text, const std::string& display, const std::string& key,
                                std::vector<ProfilePoint>& points);
CsvReadResult parse_weld_csv(std::string_view text, const std::string& display, const std::string& key,
                             std::vector<WeldPoint>& points);

}  // namespace rw
