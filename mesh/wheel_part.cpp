#include "mesh/wheel_part.hpp"

#include "mesh/grading.hpp"
#include "mesh/section_levels.hpp"
#include "mesh/swept_part.hpp"
#include "mesh/wheel_section_mesh.hpp"

#include <algorithm>
#include <cmath>
#include <map>

namespace rw::mesh {
namespace {

// Largest cell angle [rad] at level 0 (the rim: (0.0775)^2 / 6 = 0.1 % volume error)
// and at the merged levels (web and hub, a third of the wheel's volume: 0.33 % there).
constexpr double kMaxCellAngle = 0.0775, kMaxMergedCellAngle = 0.14;

}  // namespace

WheelPart build_wheel_part(const TrackModelParams& p, const TreadProfile& tread, const std::array<double, 3>& c,
                           double contact_a) {
  const WheelParams& w = p.wheel;
  const MeshControls& m = p.mesh;
  const double R0 = w.rolling_radius_m, r_in = R0 - w.rim_thickness_m;
  WheelGeometry g{tread, R0, r_in, 0, 0, 0, 0, w.hub_bore_radius_m, w.hub_outer_radius_m};
  const double a_mid = 0.5 * (tread.a_front() + tread.a_back());
  g.web_lo = a_mid - w.web_thickness_m / 2;
  g.web_hi = a_mid + w.web_thickness_m / 2;
  g.hub_lo = a_mid - w.hub_width_m / 2;
  g.hub_hi = a_mid + w.hub_width_m / 2;

  // Level 0 around the circle (arc length s at R0 from the initial contact, + toward +x).
  WheelPart out;
  const double C = 2 * M_PI * R0;
  const double run = p.run.end_x_m - p.run.start_x_m;
  // Arc lengths (from the initial contact) of the tread that rolls over the fine zone.
  const double f0 = std::max(m.fine_zone_start_m, p.run.start_x_m) - p.run.start_x_m;
  const double f1 = std::min(m.fine_zone_end_m, p.run.end_x_m) - p.run.start_x_m;
  SizeField field;
  field.period = C;
  // A cell of angle t revolves its section into a chord prism of sin(t) / t ~ 1 - t^2 / 6
  // of the exact volume: no cell wider than kMaxCellAngle (volume error <= 0.1 %).
  const double max_arc = kMaxCellAngle * R0;
  field.max_size = std::min({m.coarse_size_m, 2 * m.section_size_m, max_arc});
  field.ratio = m.grading_ratio;
  field.zones.push_back({-m.path_margin_m, run + m.path_margin_m, m.path_size_m});
  // s is the arc length at R0: the fine arc's cells are scaled so that the tread
  // edges stay within the contact size up to the largest tread radius in the band.
  const double bw = m.fine_band_half_width_m;
  const double band_lo = std::min(0.0, contact_a) - bw, band_hi = std::max(0.0, contact_a) + bw;
  double r_band = R0;
  for (int k = 0; k <= 64; ++k) {
    const double a = std::clamp(band_lo + (band_hi - band_lo) * k / 64, tread.a_front(), tread.a_back());
    r_band = std::max(r_band, R0 + tread.offset(a));
  }
  if (f1 > f0) field.zones.push_back({f0, f1, m.contact_size_m * R0 / r_band});
  out.fine_arc_begin = f0 / R0;
  out.fine_arc_end = f1 / R0;
  out.path_arc_begin = -m.path_margin_m / R0;
  out.path_arc_end = (run + m.path_margin_m) / R0;
  std::vector<double> s0 = graded_nodes(0.0, C, field, {});
  s0.back() = C;
  out.circumferential_cells = static_cast<int>(s0.size()) - 1;
  // Up to three merges of the path cells (near the axle the circumference is ~3.5
  // times shorter than at the tread), none beyond kMaxMergedCellAngle.
  const double max_merged = kMaxMergedCellAngle * R0;
  out.levels = build_sweep_levels(std::move(s0), true, m.path_size_m,
                                                {std::min(3 * m.path_size_m, max_merged) * 1.01,
                                                 std::min(9 * m.path_size_m, max_merged) * 1.01,
                                                 std::min(27 * m.path_size_m, max_merged) * 1.01},
                                                {});
  const SweepLevels& levels = out.levels;
  out.transition_levels = levels.count() - 1;

  std::vector<double> rows;
  const int n_rows = std::max(2, static_cast<int>(std::ceil((r_in - w.hub_outer_radius_m) / m.section_size_m - 1e-9)));
  for (int k = 0; k <= n_rows; ++k) rows.push_back(w.hub_outer_radius_m + (r_in - w.hub_outer_radius_m) * k / n_rows);
  rows.back() = r_in;
  const SurfaceLayer layer = surface_layer_for(m);
  out.section = mesh_wheel_section(
      g, {m.contact_size_m, m.section_size_m, m.grading_ratio, band_lo, band_hi, contact_a, m.fine_depth_m, layer},
      rows);
  const SectionMesh& sec = out.section;

  // Levels by region: level 0 in the layer's path rows over the tread columns of the
  // fine band, widened until the next column is wide enough for the corner template
  // (the transition quads around level 0 are then the layer's last row, which is
  // tall enough, and those columns); the rest of the rim level 1; the web and the hub
  // as coarse as their cells allow (the circumference shrinks toward the axle).
  std::map<int, double> col_width;  // layer column -> width at the tread
  int col_lo = 1 << 20, col_hi = -1;
  for (std::size_t q = 0; q < sec.quads.size(); ++q) {
    if (sec.quad_depth_row[q] != 0 || sec.quad_column[q] < 0) continue;
    const auto& qd = sec.quads[q];
    col_width[sec.quad_column[q]] = std::abs(sec.nodes[qd[1]].x() - sec.nodes[qd[0]].x());
    const double a = quad_centroid(sec, static_cast<int>(q)).x();
    if (a > band_lo && a < band_hi) {
      col_lo = std::min(col_lo, sec.quad_column[q]);
      col_hi = std::max(col_hi, sec.quad_column[q]);
    }
  }
  const double corner_rung = std::max(kMinRungRatio * levels.nominal[0], kTemplateLengthFraction * m.contact_size_m / kCornerThinness);
  while (col_width.count(col_lo - 1) && col_width[col_lo - 1] < corner_rung) --col_lo;
  while (col_width.count(col_hi + 1) && col_width[col_hi + 1] < corner_rung) ++col_hi;
  LevelRules rules;
  rules.quad_level.resize(sec.quads.size());
  rules.exact.resize(sec.quads.size());
  for (std::size_t q = 0; q < sec.quads.size(); ++q) {
    const int row = sec.quad_depth_row[q], col = sec.quad_column[q];
    const bool contact = row >= 0 && row < sec.layer_path_rows && col >= col_lo && col <= col_hi;
    rules.exact[q] = contact;
    const Vec2 pc = quad_centroid(sec, static_cast<int>(q));
    const int sized = coarsest_level_for(levels, std::sqrt(quad_area(sec, static_cast<int>(q))), pc.y() / R0);
    rules.quad_level[q] = contact ? 0 : (sec.quad_block[q] == kRim ? std::min(1, levels.count() - 1) : std::max(1, sized));
  }
  auto place = [&](const Vec2& q, double s) {
    const double th = s / R0;
    return std::array<double, 3>{c[0] + q.y() * std::sin(th), c[1] + q.x(), c[2] - q.y() * std::cos(th)};
  };
  rules.levels = &levels;
  rules.place = place;
  rules.reversed = true;  // (a, r, -theta) is right-handed
  rules.min_length = kTemplateLengthFraction * m.contact_size_m;
  out.node_level = section_node_levels(sec, rules);

  SweepInput in;
  in.section = &sec;
  in.levels = &levels;
  in.node_level = &out.node_level;
  in.reversed = rules.reversed;
  in.place = place;
  in.min_gap = rules.min_length;
  in.classify = [](int, double, double) { return std::make_pair(Index{kPartWheel}, Index{kWheelSteel}); };
  SweptPart sw = sweep_section(in);
  out.mesh = std::move(sw.mesh);
  std::vector<Index>& bore = out.mesh.node_sets["hub_bore"];
  for (const SweptPart::TaggedFace& tf : sw.tagged) {
    if (tf.tag == EdgeTag::Tread) out.mesh.faces["wheel_tread"].push_back(tf.face);
    if (tf.tag == EdgeTag::Bore) bore.insert(bore.end(), tf.face.nodes.begin(), tf.face.nodes.end());
  }
  return out;
}

}  // namespace rw::mesh
