#include "cases/run/output_folder.hpp"

#include "cases/config/case_loader.hpp"
#include "cases/config/case_writer.hpp"
#include "cases/pictures/run_layout.hpp"

namespace rw {

std::string check_output_folder(const std::filesystem::path& dir, const CaseConfig& c, bool force) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (force || !fs::exists(dir, ec) || fs::is_empty(dir, ec)) return "";
  const fs::path case_file = dir / pictures::kCaseFile;
  const std::string hint = " (use another --out folder, or --force to overwrite)";
  if (!fs::is_regular_file(case_file, ec))
    return dir.string() + " is not empty and holds no " + pictures::kCaseFile + ": not a railweld run folder" + hint;
  const CaseLoad other = load_case(case_file);
  if (!other.ok()) return case_file.string() + " does not load as a case: " + other.errors.front() + hint;
  if (case_hash(other.config) != case_hash(c))
    return dir.string() + " holds the results of another case (\"" + other.config.case_info.name + "\", hash " +
           case_hash(other.config) + "; this case's hash is " + case_hash(c) + ")" + hint;
  return "";
}

}  // namespace rw
