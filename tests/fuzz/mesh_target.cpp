#include "cases/config/csv_inputs.hpp"
#include "cases/config/schema.hpp"
#include "mesh/mesh_error.hpp"
#include "mesh/params.hpp"
#include "mesh/placement.hpp"
#include "mesh/rail_section_mesh.hpp"
#include "mesh/section_levels.hpp"
#include "mesh/weld_shape.hpp"
#include "mesh/wheel_section_mesh.hpp"
#include "tests/fuzz/contract.hpp"
#include "tests/fuzz/fuzz_targets.hpp"

#include <cmath>
#include <functional>

namespace rw::fuzz {

namespace {

// Reads the input as small unsigned numbers; past its end every read is 0.
class ByteReader {
 public:
  explicit ByteReader(std::string_view s) : s_(s) {}
  unsigned byte() { return i_ < s_.size() ? static_cast<unsigned char>(s_[i_++]) : 0u; }
  double unit() { return (byte() * 256.0 + byte()) / 65535.0; }  // [0, 1]

 private:
  std::string_view s_;
  std::size_t i_ = 0;
};

// n points along [lo, hi] (each end moved by up to +- 5 mm) on `nominal`, with
// perturbations of one decade between 0.1 um and 1 m; x jittered on request.
std::vector<mesh::Point2> perturbed(ByteReader& in, double lo, double hi, const std::function<double(double)>& nominal) {
  const int n = 3 + static_cast<int>(in.byte() % 38);
  const double scale = std::pow(10.0, -7.0 + 7.0 * in.unit());
  const bool jitter_x = in.byte() & 1;
  lo += 0.01 * (in.unit() - 0.5);
  hi += 0.01 * (in.unit() - 0.5);
  std::vector<mesh::Point2> p;
  for (int k = 0; k < n; ++k) {
    double x = lo + (hi - lo) * k / (n - 1);
    if (jitter_x) x += scale * (in.unit() - 0.5);
    p.push_back({x, nominal(x) + scale * (in.unit() - 0.5)});
  }
  return p;
}

// The points as a case's CSV file carries them: only what the reader accepts
// reaches the mesh (`accepted` false otherwise).
std::vector<mesh::Point2> through_profile_csv(const std::vector<mesh::Point2>& p, bool& accepted) {
  std::string text = "y_m,z_m\n";
  for (const mesh::Point2& q : p) text += shortest_number(q[0]) + "," + shortest_number(q[1]) + "\n";
  std::vector<ProfilePoint> read;
  accepted = parse_profile_csv(text, "fuzz.csv", "rail.profile", read).ok();
  std::vector<mesh::Point2> out;
  for (const ProfilePoint& q : read) out.push_back({q.y_m, q.z_m});
  return out;
}

std::vector<mesh::Point2> through_weld_csv(const std::vector<mesh::Point2>& p, bool& accepted) {
  std::string text = "x_m,z_mm\n";
  for (const mesh::Point2& q : p) text += shortest_number(q[0]) + "," + shortest_number(q[1] * 1e3) + "\n";
  std::vector<WeldPoint> read;
  accepted = parse_weld_csv(text, "fuzz.csv", "weld.profile_csv", read).ok();
  std::vector<mesh::Point2> out;
  for (const WeldPoint& q : read) out.push_back({q.x_m, q.z_mm * 1e-3});
  return out;
}

// The defaults of the coarse mesh around the rail and wheel sections.
struct Model {
  mesh::TrackModelParams p;
  double cant;
  mesh::RailSection rail;
  mesh::TreadProfile tread;
  Model()
      : p(with_coarse()),
        cant(std::atan(1.0 / p.rail.inclination_denominator)),
        rail(mesh::build_rail_section(mesh::rail_drawing(p.rail.profile), {})),
        tread(mesh::TreadProfile::from_table(mesh::wheel_profile_table(p.wheel.profile), a_front(), a_back())) {}
  static mesh::TrackModelParams with_coarse() {
    mesh::TrackModelParams p;
    p.mesh = mesh::mesh_preset("coarse");
    return p;
  }
  double a_back() const { return p.wheel.rolling_circle_from_back_m; }
  double a_front() const { return a_back() - p.wheel.rim_width_m; }
  mesh::SectionSizing sizing(double lo, double hi, double contact) const {
    const mesh::MeshControls& m = p.mesh;
    const double bw = m.fine_band_half_width_m;
    return {m.contact_size_m, m.section_size_m, m.grading_ratio, lo - bw, hi + bw, contact, m.fine_depth_m,
            mesh::surface_layer_for(m)};
  }
};

const Model& model() {
  static const Model m;
  return m;
}

void mesh_crown(const std::vector<mesh::Point2>& crown) {
  const Model& m = model();
  const mesh::RailSection rail = mesh::build_rail_section(mesh::rail_drawing(m.p.rail.profile), crown);
  const mesh::PlacementResult pl = mesh::place_wheel(rail, m.cant, m.tread, m.p.wheel.rolling_radius_m, 0.0);
  mesh::mesh_rail_section(rail, m.sizing(std::min(pl.contact_v, pl.rolling_v), std::max(pl.contact_v, pl.rolling_v),
                                         pl.contact_v));
}

void mesh_tread(const std::vector<mesh::Point2>& points) {
  const Model& m = model();
  const mesh::WheelParams& w = m.p.wheel;
  const mesh::TreadProfile tread = mesh::TreadProfile::from_points(points, m.a_front(), m.a_back());
  const mesh::PlacementResult pl = mesh::place_wheel(m.rail, m.cant, tread, w.rolling_radius_m, 0.0);
  const double r_in = w.rolling_radius_m - w.rim_thickness_m, a_mid = 0.5 * (m.a_front() + m.a_back());
  const mesh::WheelGeometry g{tread,
                              w.rolling_radius_m,
                              r_in,
                              a_mid - w.web_thickness_m / 2,
                              a_mid + w.web_thickness_m / 2,
                              a_mid - w.hub_width_m / 2,
                              a_mid + w.hub_width_m / 2,
                              w.hub_bore_radius_m,
                              w.hub_outer_radius_m};
  const int rows = static_cast<int>(std::ceil((r_in - w.hub_outer_radius_m) / m.p.mesh.section_size_m));
  std::vector<double> web_rows;
  for (int k = 0; k <= rows; ++k) web_rows.push_back(w.hub_outer_radius_m + (r_in - w.hub_outer_radius_m) * k / rows);
  mesh::mesh_wheel_section(g, m.sizing(std::min(0.0, pl.contact_a), std::max(0.0, pl.contact_a), pl.contact_a),
                           web_rows);
}

std::string shape_weld(const std::vector<mesh::Point2>& points) {
  mesh::TrackModelParams p = model().p;
  p.weld.shape = mesh::WeldShapeKind::Measured;
  p.weld.measured = points;
  mesh::validate(p);
  const mesh::WeldShape shape(p.weld);
  for (int k = 0; k <= 1000; ++k) {
    const double x = -0.5 + k * 1e-3;
    if (!std::isfinite(shape(x))) return "weld shape not finite at x = " + shortest_number(x);
  }
  return "";
}

}  // namespace

std::string mesh_profiles(std::string_view input) {
  ByteReader in(input);
  const Model& m = model();
  const unsigned mode = in.byte() % 3;
  bool accepted = false;
  try {
    if (mode == 0) {
      const double v0 = m.rail.side[0].side_top.x(), v1 = m.rail.side[1].side_top.x();
      const auto crown = through_profile_csv(perturbed(in, v0, v1, m.rail.crown_height), accepted);
      if (accepted) mesh_crown(crown);
    } else if (mode == 1) {
      const auto offset = [&](double a) { return m.tread.offset(a); };
      const auto tread = through_profile_csv(perturbed(in, m.a_front(), m.a_back(), offset), accepted);
      if (accepted) mesh_tread(tread);
    } else {
      // A proud weld of 0.2 mm over +- 50 mm, as measured_weld.csv.
      const auto bump = [](double x) { return std::abs(x) < 0.05 ? 0.2e-3 * std::pow(std::cos(M_PI * x / 0.1), 2) : 0.0; };
      const auto weld = through_weld_csv(perturbed(in, -0.1, 0.1, bump), accepted);
      if (accepted) return shape_weld(weld);
    }
  } catch (const mesh::MeshError& e) {
    if (std::string(e.what()).empty()) return "a MeshError without a message";
  }
  return "";
}

}  // namespace rw::fuzz
