// Loading a case: the TOML file, then the overrides (--set, or a sweep run's
// grid values) in order, each validated against the schema; then preset
// resolution, the CSV files the case names, keys stated but without effect,
// and the rules between keys. A key stated without effect (a weld depth with
// weld.shape = "none") is an error, unless a later source (an override) set
// the key that disables it: then it is a note. ALL errors are collected, one line each:
//   FILE:LINE: section.key: what is wrong (expected ...)
// (an override names itself instead of FILE:LINE, e.g. "--set run.speed_kmh=-3").
// Errors are sorted by source (the file, then each override) and line. The
// rules between keys are checked only for keys whose own values were valid.
// Nothing is written anywhere. Paths in the case are relative to the case
// file, paths in an override relative to Override::base_dir.
#pragma once

#include "cases/config/case_config.hpp"

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace rw {

struct Override {
  std::string key;                  // "run.speed_kmh"
  std::string value;                // a TOML literal; for string keys a bare word is taken as the string
  std::string origin;               // names the override in errors; "" = "--set KEY=VALUE"
  std::filesystem::path base_dir;   // relative paths in the value start here ("" = working directory)
};

// Parses "section.key=value" (the argument of --set). Returns "" and fills
// `out`, or an error line naming the argument.
std::string parse_set_argument(std::string_view argument, Override& out);

struct CaseLoad {
  CaseConfig config;                     // resolved; meaningful only when ok()
  std::vector<std::string> errors;       // one line each
  std::vector<std::string> notes;        // one line each: stated keys a later override made ineffective
  std::vector<std::string> stated_keys;  // keys the file or an override gave, schema order
  bool ok() const { return errors.empty(); }
};

// The toml++ version the loader was built with ("3.3.0"), for `railweld info`.
std::string toml_library_version();

// Reads and validates a case file (shown in errors as `file` is spelt).
CaseLoad load_case(const std::filesystem::path& file, const std::vector<Override>& overrides = {});

// The same on TOML text: `label` stands for the file in errors, `base_dir`
// is where the case's relative paths start.
CaseLoad load_case_text(std::string_view toml, const std::string& label, const std::filesystem::path& base_dir,
                        const std::vector<Override>& overrides = {});

}  // namespace rw
