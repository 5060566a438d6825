#include "tests/fuzz/contract.hpp"
#include "tests/fuzz/fuzz_targets.hpp"

namespace rw::fuzz {

std::string case_toml(std::string_view input) {
  return check_case_load(load_case_text(input, "fuzz.toml", data_dir()));
}

std::string set_argument(std::string_view input) {
  Override o;
  if (const std::string error = parse_set_argument(input, o); !error.empty()) return check_lines({error}, "error");
  o.base_dir = data_dir();
  return check_case_load(load_case_text("", "fuzz.toml", data_dir(), {o}));
}

}  // namespace rw::fuzz
