#include "mesh/rail_part.hpp"

#include "mesh/grading.hpp"
#include "mesh/placement.hpp"
#include "mesh/rail_section_mesh.hpp"
#include "mesh/section_levels.hpp"
#include "mesh/swept_part.hpp"

#include <algorithm>
#include <cmath>

namespace rw::mesh {
namespace {

// Level-0 node layers along the rail.
std::vector<double> rail_layers(const TrackModelParams& p) {
  const MeshControls& m = p.mesh;
  const double x0 = p.rail.centre_x_m - p.rail.length_m / 2, x1 = p.rail.centre_x_m + p.rail.length_m / 2;
  SizeField f;
  f.zones = {{m.fine_zone_start_m, m.fine_zone_end_m, m.contact_size_m},
             {p.run.start_x_m - m.path_margin_m, p.run.end_x_m + m.path_margin_m, m.path_size_m}};
  f.max_size = m.coarse_size_m;
  f.ratio = m.grading_ratio;
  // The weld band edges must be nodes; the start position gets one when not too close.
  return graded_nodes(x0, x1, f, {-p.weld.band_width_m / 2, p.weld.band_width_m / 2, p.run.start_x_m});
}

}  // namespace

RailPart build_rail_part(const TrackModelParams& p, const RailSection& s, double cant, double contact_v,
                         double rolling_v, const WeldShape& weld) {
  const MeshControls& m = p.mesh;
  RailPart r;
  const double bw = m.fine_band_half_width_m;
  const double band_lo = std::min(contact_v, rolling_v) - bw, band_hi = std::max(contact_v, rolling_v) + bw;
  const SurfaceLayer layer = surface_layer_for(m);
  r.section = mesh_rail_section(s, {m.contact_size_m, m.section_size_m, m.grading_ratio, band_lo, band_hi, contact_v,
                                    m.fine_depth_m, layer});
  const SectionMesh& sec = r.section;
  // Levels along x: path cells merged by 3, then up to the coarse size; the weld band
  // edges stay node layers at every level.
  const double half_band = p.weld.band_width_m / 2;
  r.levels = build_sweep_levels(rail_layers(p), false, m.path_size_m,
                                {std::min(m.coarse_size_m, 3 * m.path_size_m) * 1.01, m.coarse_size_m * 1.01},
                                {-half_band, half_band});

  // Levels by region: the running-surface layer's path rows across the whole head
  // (level 0: the transition row below them then has rungs of the layer's last row
  // and no corners), the rest of the head and the head-fillet rows of the web level
  // 1, the web and foot below level 2.
  auto depth = [&](const Vec2& q) { return std::max(0.0, s.crown_height(q.x()) - q.y()); };
  LevelRules rules;
  rules.quad_level.resize(sec.quads.size());
  rules.exact.resize(sec.quads.size());
  const int top = r.levels.count() - 1;
  for (std::size_t q = 0; q < sec.quads.size(); ++q) {
    const int row = sec.quad_depth_row[q], block = sec.quad_block[q];
    const bool head = block == kHeadCentre || block == kHeadLeft || block == kHeadRight;
    const bool contact = head && row >= 0 && row < sec.layer_path_rows;
    rules.exact[q] = contact;
    const bool upper = head || (block == kWeb && quad_centroid(sec, static_cast<int>(q)).y() > s.side[0].web_top.y());
    rules.quad_level[q] = contact ? 0 : std::min(top, upper ? 1 : 2);
  }
  // One level over the foot bottom: the fastener pads integrate over plain faces.
  rules.same_level.emplace_back();
  for (const SectionMesh::TaggedEdge& te : sec.edges) {
    if (te.tag != EdgeTag::FootBottom) continue;
    rules.same_level.back().push_back(sec.quads[te.quad][te.local]);
    rules.same_level.back().push_back(sec.quads[te.quad][(te.local + 1) % 4]);
  }
  // The weld offset fades with depth (smooth quadratic): 1 on the crown, 0 from the
  // decay depth down, so crown nodes follow z(x) exactly.
  auto place = [&](const Vec2& q, double x) {
    const Vec2 laid = lay_rail_point(q.x(), q.y(), cant);
    const double t = std::max(0.0, 1.0 - depth(q) / p.weld.decay_depth_m);
    return std::array<double, 3>{x, laid.x(), laid.y() + t * t * weld(x)};
  };
  rules.levels = &r.levels;
  rules.place = place;
  rules.min_length = kTemplateLengthFraction * m.contact_size_m;
  r.node_level = section_node_levels(sec, rules);

  SweepInput in;
  in.section = &sec;
  in.levels = &r.levels;
  in.node_level = &r.node_level;
  in.place = place;
  in.min_gap = rules.min_length;
  in.classify = [&](int, double lo, double hi) {
    const double xm = 0.5 * (lo + hi);
    const bool in_weld = xm > -half_band && xm < half_band;
    return std::make_pair(in_weld ? kPartWeld : kPartRail, in_weld ? kWeldMetal : kRailSteel);
  };
  SweptPart sw = sweep_section(in);
  r.mesh = std::move(sw.mesh);
  const double path_lo = p.run.start_x_m - m.path_margin_m, path_hi = p.run.end_x_m + m.path_margin_m;
  for (const SweptPart::TaggedFace& tf : sw.tagged) {
    if (tf.tag == EdgeTag::FootBottom) r.mesh.faces["rail_foot_bottom"].push_back(tf.face);
    if (tf.tag != EdgeTag::Crown) continue;
    double lo = 1e300, hi = -1e300;
    for (Index n : tf.face.nodes) {
      lo = std::min(lo, sw.node_s[n]);
      hi = std::max(hi, sw.node_s[n]);
    }
    if (hi > path_lo && lo < path_hi) r.mesh.faces["rail_top"].push_back(tf.face);
  }
  r.mesh.faces["rail_end_min_x"] = std::move(sw.ends[0]);
  r.mesh.faces["rail_end_max_x"] = std::move(sw.ends[1]);
  return r;
}

}  // namespace rw::mesh
