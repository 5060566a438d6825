#include "tests/fuzz/fuzz_targets.hpp"

#include <utility>

namespace rw::fuzz {

Target find_target(std::string_view name) {
  static constexpr std::pair<std::string_view, Target> kTargets[] = {
      {"case_toml", case_toml},     {"set_argument", set_argument}, {"sweep_toml", sweep_toml},
      {"profile_csv", profile_csv}, {"weld_csv", weld_csv},         {"mesh_profiles", mesh_profiles},
  };
  for (const auto& [n, t] : kTargets)
    if (n == name) return t;
  return nullptr;
}

}  // namespace rw::fuzz
