// Checks shared by the fuzz targets (see fuzz_targets.hpp). Each returns "" when
// the contract holds, else what broke, quoting the offending text.
#pragma once

#include "cases/config/case_loader.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace rw::fuzz {

// Where relative paths of fuzzed cases and sweeps start: the shipped cases/ folder.
std::filesystem::path data_dir();

// Every line non-empty and printable: no newline or other control character
// (ASCII < 0x20, 0x7f) to break it or garble a terminal; `what` names the list ("errors").
std::string check_lines(const std::vector<std::string>& lines, const std::string& what);

// A load's errors and notes are lines; an accepted case written back with
// case_to_toml loads again to the same text and the same case hash.
std::string check_case_load(const CaseLoad& load);

}  // namespace rw::fuzz
