// The parser contracts checked by the fuzz targets (tests/fuzz/clang/, libFuzzer)
// and by test_fuzz on the saved regression inputs (tests/fuzz/regressions/TARGET/).
// Each function feeds one input (any bytes) to a parser and checks what it
// promises; it returns "" when the contract holds, else what broke. A crash, a
// hang, an exception other than the documented one (rw::mesh::MeshError) or a
// sanitizer report is a failure too: the caller sees it as such.
//
// Contracts shared by all: every error and note is one non-empty printable line
// (no control characters); a
// rejected input has at least one error and yields no data.
//   case_toml      load_case_text(input); an accepted case written back with
//                  case_to_toml loads again, to the same text and case hash.
//   set_argument   parse_set_argument(input), then load_case_text("" + that
//                  override); an accepted case round-trips as above.
//   sweep_toml     load_sweep_text(input); expand_sweep gives the grid's product
//                  of runs with distinct ids, every axis value reads back (as the
//                  loader reads an override) to itself; small sweeps also go
//                  through check_sweep_runs.
//   profile_csv    parse_profile_csv(input); accepted points: >= 3, finite,
//                  |y|, |z| <= 1 m, no repeated consecutive point.
//   weld_csv       parse_weld_csv(input); accepted points: >= 3, x strictly
//                  increasing, |z| <= 5 mm, |z| <= 0.01 mm at both ends, not all 0.
//   mesh_profiles  bytes decoded into a measured rail crown, wheel tread or weld
//                  profile (through the CSV reader, so only what a case can
//                  carry), then the cross-section meshing and wheel placement:
//                  either a result or a MeshError.
// Relative paths in cases and sweeps start in the shipped cases/ folder
// (RAILWELD_SOURCE_DIR/cases), so inputs may name demo.toml or measured_weld.csv.
#pragma once

#include <string>
#include <string_view>

namespace rw::fuzz {

std::string case_toml(std::string_view input);
std::string set_argument(std::string_view input);
std::string sweep_toml(std::string_view input);
std::string profile_csv(std::string_view input);
std::string weld_csv(std::string_view input);
std::string mesh_profiles(std::string_view input);

// The targets by name ("case_toml", ...), for the fuzzer entry point and the regression test.
using Target = std::string (*)(std::string_view);
Target find_target(std::string_view name);

}  // namespace rw::fuzz
