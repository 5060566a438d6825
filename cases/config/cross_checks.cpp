#include "cases/config/cross_checks.hpp"

#include "cases/config/schema.hpp"

#include <algorithm>
#include <cmath>

namespace rw {

namespace {

std::string num(double v) { return shortest_number(v); }

// Positions that matter to the result stay one fastener spacing inside the
// rail ends: the end spans carry the absorbing dashpots and the end support.
double interior_half_length(const CaseConfig& c) { return c.rail.length_m / 2 - c.fasteners.spacing_m; }

std::string steel_problem_yield(const SteelConfig& s) {
  return s.yield_Pa < s.E_Pa ? ""
                             : "yield_Pa = " + num(s.yield_Pa) + " is not below E_Pa = " + num(s.E_Pa) +
                                   " (expected yield_Pa < E_Pa)";
}

std::string steel_problem_tangent(const SteelConfig& s) {
  if (s.hardening != HardeningLaw::kBilinear || s.tangent_modulus_Pa < s.E_Pa) return "";
  return "tangent_modulus_Pa = " + num(s.tangent_modulus_Pa) + " is not below E_Pa = " + num(s.E_Pa) +
         " (expected 0 <= tangent_modulus_Pa < E_Pa)";
}

std::string steel_problem_table(const SteelConfig& s) {
  if (s.hardening != HardeningLaw::kTable) return "";
  const auto& t = s.hardening_table;
  if (t.empty()) return "hardening = \"table\" but hardening_table is empty (expected [[0, yield_Pa], ...])";
  if (t[0].plastic_strain != 0 || t[0].flow_stress_Pa != s.yield_Pa)
    return "hardening_table starts at [" + num(t[0].plastic_strain) + ", " + num(t[0].flow_stress_Pa) +
           "] (expected the first row [0, yield_Pa] = [0, " + num(s.yield_Pa) + "])";
  for (std::size_t i = 1; i < t.size(); ++i) {
    if (!(t[i].plastic_strain > t[i - 1].plastic_strain))
      return "hardening_table row " + std::to_string(i + 1) + ": plastic strain " + num(t[i].plastic_strain) +
             " does not increase (expected strictly increasing plastic strain)";
    if (t[i].flow_stress_Pa < t[i - 1].flow_stress_Pa)
      return "hardening_table row " + std::to_string(i + 1) + ": flow stress " + num(t[i].flow_stress_Pa) +
             " decreases (expected a flow stress that does not decrease)";
  }
  return "";
}

std::vector<CrossCheck> build_checks() {
  std::vector<CrossCheck> v;
  v.push_back({{"run.start_x_m", "run.end_x_m"}, {"run.mode"}, [](const CaseConfig& c) -> std::string {
                 if (c.run.mode == RunMode::kStatic || c.run.start_x_m < c.run.end_x_m) return "";
                 return "start_x_m = " + num(c.run.start_x_m) + " m is not before end_x_m = " + num(c.run.end_x_m) +
                        " m (expected start_x_m < end_x_m)";
               }});
  v.push_back({{"run.start_x_m", "run.end_x_m", "rail.length_m", "fasteners.spacing_m"}, {"run.mode"},
               [](const CaseConfig& c) -> std::string {
                 const double h = interior_half_length(c);
                 const double lo = c.run.start_x_m;
                 const double hi = c.run.mode == RunMode::kStatic ? lo : c.run.end_x_m;
                 if (lo >= -h && hi <= h) return "";
                 return "the wheel path [" + num(lo) + ", " + num(hi) + "] m leaves the rail's interior [" +
                        num(-h) + ", " + num(h) + "] m (expected |x| <= rail.length_m/2 - fasteners.spacing_m)";
               }});
  v.push_back({{"weld.short_wavelength_m", "weld.long_wavelength_m"}, {"weld.shape"}, [](const CaseConfig& c) -> std::string {
                 const WeldConfig& w = c.weld;
                 if (w.shape != WeldShape::kStandard || w.short_wavelength_m < w.long_wavelength_m) return "";
                 return "short_wavelength_m = " + num(w.short_wavelength_m) + " m is not shorter than long_wavelength_m = " +
                        num(w.long_wavelength_m) + " m (expected short_wavelength_m < long_wavelength_m)";
               }});
  v.push_back({{"weld.short_wavelength_m", "mesh.contact_size_m"}, {"weld.shape"}, [](const CaseConfig& c) -> std::string {
                 // Fewer than 5 elements per wavelength cannot represent a cosine bump.
                 if (c.weld.shape != WeldShape::kStandard || c.weld.short_wavelength_m >= 5 * c.mesh.contact_size_m)
                   return "";
                 return "short_wavelength_m = " + num(c.weld.short_wavelength_m) + " m spans fewer than 5 contact elements of " +
                        num(c.mesh.contact_size_m) + " m (expected short_wavelength_m >= 5 x mesh.contact_size_m)";
               }});
  v.push_back({{"weld.profile_csv"}, {"weld.shape"}, [](const CaseConfig& c) -> std::string {
                 if (c.weld.shape != WeldShape::kCsv || !c.weld.profile_csv.empty()) return "";
                 return "shape = \"csv\" needs a profile (expected weld.profile_csv = \"FILE.csv\")";
               }});
  v.push_back({{"weld.long_wavelength_m", "weld.short_wavelength_m", "weld.long_wave_depth_mm", "weld.profile_csv",
                "rail.length_m", "fasteners.spacing_m"},
               {"weld.shape"},
               [](const CaseConfig& c) -> std::string {
                 const double h = interior_half_length(c);
                 const XRange r = irregularity_extent(c);
                 if (c.weld.shape == WeldShape::kNone || (r.from_m >= -h && r.to_m <= h)) return "";
                 return "the weld irregularity [" + num(r.from_m) + ", " + num(r.to_m) +
                        "] m reaches beyond the rail's interior [" + num(-h) + ", " + num(h) +
                        "] m (expected it within rail.length_m/2 - fasteners.spacing_m of the weld)";
               }});
  v.push_back({{"weld.band_width_m", "rail.length_m", "fasteners.spacing_m"}, {}, [](const CaseConfig& c) -> std::string {
                 const double h = interior_half_length(c);
                 if (c.weld.band_width_m / 2 <= h) return "";
                 return "the weld band (" + num(c.weld.band_width_m) + " m) is longer than the rail's interior (" +
                        num(2 * h) + " m) (expected band_width_m <= rail.length_m - 2 x fasteners.spacing_m)";
               }});
  v.push_back({{"fasteners.weld_offset_m", "fasteners.spacing_m"}, {}, [](const CaseConfig& c) -> std::string {
                 if (c.fasteners.weld_offset_m <= c.fasteners.spacing_m / 2) return "";
                 return "weld_offset_m = " + num(c.fasteners.weld_offset_m) + " m is more than half the spacing " +
                        num(c.fasteners.spacing_m) + " m (expected the distance to the nearest fastener, <= spacing_m/2)";
               }});
  v.push_back({{"fasteners.pad_length_m", "fasteners.spacing_m"}, {}, [](const CaseConfig& c) -> std::string {
                 if (c.fasteners.pad_length_m < c.fasteners.spacing_m) return "";
                 return "pad_length_m = " + num(c.fasteners.pad_length_m) + " m does not fit in the spacing " +
                        num(c.fasteners.spacing_m) + " m (expected pad_length_m < spacing_m)";
               }});
  v.push_back({{"wheel.hub_bore_radius_m", "wheel.rim_thickness_m", "wheel.rolling_radius_m"}, {},
               [](const CaseConfig& c) -> std::string {
                 const WheelConfig& w = c.wheel;
                 if (w.hub_bore_radius_m + w.rim_thickness_m < w.rolling_radius_m) return "";
                 return "hub_bore_radius_m + rim_thickness_m = " + num(w.hub_bore_radius_m + w.rim_thickness_m) +
                        " m leaves no room for the web under rolling_radius_m = " + num(w.rolling_radius_m) +
                        " m (expected hub_bore_radius_m + rim_thickness_m < rolling_radius_m)";
               }});
  v.push_back({{"wheel.web_thickness_m", "wheel.hub_width_m"}, {}, [](const CaseConfig& c) -> std::string {
                 if (c.wheel.web_thickness_m <= c.wheel.hub_width_m) return "";
                 return "web_thickness_m = " + num(c.wheel.web_thickness_m) + " m is wider than the hub " +
                        num(c.wheel.hub_width_m) + " m (expected web_thickness_m <= hub_width_m)";
               }});
  v.push_back({{"slab.foundation_stiffness_Pa_per_m"}, {"slab.bottom"}, [](const CaseConfig& c) -> std::string {
                 if (c.slab.bottom != SlabBottom::kFoundation || c.slab.foundation_stiffness_Pa_per_m > 0) return "";
                 return "bottom = \"foundation\" needs a foundation (expected foundation_stiffness_Pa_per_m > 0)";
               }});
  for (const auto& [body, steel] : {std::pair{"rail", &MaterialsConfig::rail}, std::pair{"wheel", &MaterialsConfig::wheel}}) {
    const std::string p = std::string("materials.") + body + ".";
    v.push_back({{p + "yield_Pa", p + "E_Pa"}, {}, [steel = steel](const CaseConfig& c) { return steel_problem_yield(c.materials.*steel); }});
    v.push_back({{p + "tangent_modulus_Pa", p + "E_Pa"}, {p + "hardening"},
                 [steel = steel](const CaseConfig& c) { return steel_problem_tangent(c.materials.*steel); }});
    v.push_back({{p + "hardening_table", p + "yield_Pa"}, {p + "hardening"},
                 [steel = steel](const CaseConfig& c) { return steel_problem_table(c.materials.*steel); }});
  }
  v.push_back({{"mesh.coarse_size_m", "mesh.contact_size_m"}, {"mesh.preset"}, [](const CaseConfig& c) -> std::string {
                 if (c.mesh.coarse_size_m >= c.mesh.contact_size_m) return "";
                 return "coarse_size_m = " + num(c.mesh.coarse_size_m) + " m is finer than contact_size_m = " +
                        num(c.mesh.contact_size_m) + " m (expected coarse_size_m >= contact_size_m)";
               }});
  v.push_back({{"mesh.fine_zone_start_m", "mesh.fine_zone_end_m"}, {}, [](const CaseConfig& c) -> std::string {
                 if (c.mesh.fine_zone_start_m < c.mesh.fine_zone_end_m) return "";
                 return "fine_zone_start_m = " + num(c.mesh.fine_zone_start_m) + " m is not before fine_zone_end_m = " +
                        num(c.mesh.fine_zone_end_m) + " m (expected fine_zone_start_m < fine_zone_end_m)";
               }});
  v.push_back({{"mesh.fine_zone_start_m", "mesh.fine_zone_end_m", "rail.length_m"}, {}, [](const CaseConfig& c) -> std::string {
                 const double h = c.rail.length_m / 2;
                 if (c.mesh.fine_zone_start_m >= -h && c.mesh.fine_zone_end_m <= h) return "";
                 return "the fine zone [" + num(c.mesh.fine_zone_start_m) + ", " + num(c.mesh.fine_zone_end_m) +
                        "] m leaves the rail [" + num(-h) + ", " + num(h) + "] m (expected it inside the rail)";
               }});
  v.push_back({{"run.history_interval_m", "run.start_x_m", "run.end_x_m"}, {"run.mode"}, [](const CaseConfig& c) -> std::string {
                 const double length = c.run.end_x_m - c.run.start_x_m;  // start >= end is its own rule
                 if (c.run.mode == RunMode::kStatic || length <= 0 || c.run.history_interval_m < length) return "";
                 return "history_interval_m = " + num(c.run.history_interval_m) + " m is not shorter than the run (" +
                        num(c.run.end_x_m - c.run.start_x_m) + " m) (expected history_interval_m < end_x_m - start_x_m)";
               }});
  return v;
}

}  // namespace

const std::vector<CrossCheck>& case_cross_checks() {
  static const std::vector<CrossCheck> checks = build_checks();
  return checks;
}

XRange irregularity_extent(const CaseConfig& c) {
  const WeldConfig& w = c.weld;
  switch (w.shape) {
    case WeldShape::kStandard: {
      const double half = (w.long_wave_depth_mm != 0 ? w.long_wavelength_m : w.short_wavelength_m) / 2;
      return {-half, half};
    }
    case WeldShape::kCsv: {
      double peak = 0;
      for (const WeldPoint& p : w.profile_points) peak = std::max(peak, std::abs(p.z_mm));
      XRange r{0, 0};
      bool found = false;
      for (const WeldPoint& p : w.profile_points)
        if (peak > 0 && std::abs(p.z_mm) >= 0.1 * peak) {
          r.from_m = found ? std::min(r.from_m, p.x_m) : p.x_m;
          r.to_m = found ? std::max(r.to_m, p.x_m) : p.x_m;
          found = true;
        }
      return r;
    }
    case WeldShape::kNone: break;
  }
  return {-w.band_width_m / 2, w.band_width_m / 2};
}

}  // namespace rw

