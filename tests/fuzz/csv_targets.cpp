#include "cases/config/csv_inputs.hpp"
#include "tests/fuzz/contract.hpp"
#include "tests/fuzz/fuzz_targets.hpp"

#include <cmath>

namespace rw::fuzz {

namespace {

// The result's error lines, and no points unless it is accepted.
std::string check_result(const CsvReadResult& r, std::size_t points) {
  if (!r.opened) return "text input reported as not opened";
  if (std::string e = check_lines(r.errors, "errors"); !e.empty()) return e;
  if (!r.ok() && points != 0) return "a rejected file gave " + std::to_string(points) + " points";
  return "";
}

}  // namespace

std::string profile_csv(std::string_view input) {
  std::vector<ProfilePoint> p;
  const CsvReadResult r = parse_profile_csv(input, "fuzz.csv", "rail.profile", p);
  if (std::string e = check_result(r, p.size()); !e.empty() || !r.ok()) return e;
  if (p.size() < 3) return "accepted " + std::to_string(p.size()) + " points";
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (!(std::abs(p[i].y_m) <= 1 && std::abs(p[i].z_m) <= 1)) return "accepted point " + std::to_string(i) + " beyond 1 m";
    if (i > 0 && p[i].y_m == p[i - 1].y_m && p[i].z_m == p[i - 1].z_m)
      return "accepted a repeated point " + std::to_string(i);
  }
  return "";
}

std::string weld_csv(std::string_view input) {
  std::vector<WeldPoint> p;
  const CsvReadResult r = parse_weld_csv(input, "fuzz.csv", "weld.profile_csv", p);
  if (std::string e = check_result(r, p.size()); !e.empty() || !r.ok()) return e;
  if (p.size() < 3) return "accepted " + std::to_string(p.size()) + " points";
  bool all_zero = true;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (!std::isfinite(p[i].x_m) || !(std::abs(p[i].z_mm) <= 5)) return "accepted point " + std::to_string(i) + " out of range";
    if (i > 0 && !(p[i].x_m > p[i - 1].x_m)) return "accepted x not increasing at point " + std::to_string(i);
    all_zero = all_zero && p[i].z_mm == 0;
  }
  if (!(std::abs(p.front().z_mm) <= 0.01 && std::abs(p.back().z_mm) <= 0.01)) return "accepted a step at an end";
  if (all_zero) return "accepted a flat profile";
  return "";
}

}  // namespace rw::fuzz
