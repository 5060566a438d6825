// The results folder of a run: refuses to overwrite another case's results. A folder
// is free when it does not exist, is empty, or holds a run of the same case (its
// case.toml loads and has the same case hash); anything else needs --force.
// Returns "" when the run may write there, else one line saying why not.
#pragma once

#include "cases/config/case_config.hpp"

#include <filesystem>
#include <string>

namespace rw {

std::string check_output_folder(const std::filesystem::path& dir, const CaseConfig& c, bool force);

}  // namespace rw
