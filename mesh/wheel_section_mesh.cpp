#include "mesh/wheel_section_mesh.hpp"

#include "mesh/grading.hpp"
#include "mesh/mesh_error.hpp"
#include "mesh/section_levels.hpp"
#include "mesh/skin_triangle.hpp"

#include <algorithm>
#include <cmath>

namespace rw::mesh {
namespace {

using Tags = std::vector<EdgeTag>;

int cells_for(double length, double size) { return std::max(1, static_cast<int>(std::ceil(length / size - 1e-9))); }

std::vector<Vec2> horizontal(double a0, double a1, double r, int cells) {
  std::vector<Vec2> p(cells + 1);
  for (int k = 0; k <= cells; ++k) p[k] = Vec2(a0 + (a1 - a0) * k / cells, r);
  p.back() = Vec2(a1, r);
  return p;
}

Tags concat(std::initializer_list<std::pair<EdgeTag, std::size_t>> parts) {
  Tags out;
  for (const auto& [t, n] : parts) out.insert(out.end(), n, t);
  return out;
}

}  // namespace

SectionMesh mesh_wheel_section(const WheelGeometry& g, const SectionSizing& z, const std::vector<double>& web_rows) {
  const double h = z.max;
  const double a0 = g.tread.a_front(), a1 = g.tread.a_back(), r_in = g.rim_inner_radius;
  Path2D tread;
  const TreadProfile prof = g.tread;
  const double R0 = g.rolling_radius;
  tread.add_graph(a0, a1, [prof, R0](double a) { return R0 + prof.offset(a); });

  SizeField field;
  field.zones = {{tread.arclength_at_u(std::max(z.band_lo, a0)), tread.arclength_at_u(std::min(z.band_hi, a1)), z.fine}};
  field.max_size = h;
  field.ratio = z.ratio;
  // Nodes at the contact line and on the rolling circle (a = 0).
  const std::vector<double> s_top =
      graded_nodes(0.0, tread.length(), field, {tread.arclength_at_u(0.0), tread.arclength_at_u(z.contact)});
  std::vector<Vec2> top = points_at(tread, s_top);
  for (Vec2& p : top) p.y() = R0 + prof.offset(p.x());  // exactly on the profile

  const int n_out = static_cast<int>(top.size()) - 1;

  // Flange root T: the first outline node beyond the fine band and the web where the
  // outline rises by kFlangeSlope. None (a flangeless tread): the layer spans the rim.
  constexpr double kFlangeSlope = 0.3;
  int iT = n_out;
  for (int i = 1; i < n_out; ++i) {
    if (top[i].x() <= std::max(z.band_hi, g.web_hi) + z.fine) continue;
    if (prof.slope(top[i].x()) >= kFlangeSlope) {
      iT = i;
      break;
    }
  }
  const bool flange = iT < n_out;
  const double aT = top[iT].x();

  // Tread layer: the layer rows straight down from the outline, front face to T,
  // fitted to the rim with room below for the merge row (ratio x the last row) and
  // one core row.
  const std::vector<Vec2> tread_top(top.begin(), top.begin() + iT + 1);
  double room = 1e300;
  for (const Vec2& p : tread_top) room = std::min(room, p.y() - r_in);
  const SurfaceLayer fit = z.layer.fitted(room, std::max(z.ratio, 1.0) + 1, "wheel section (rim under the tread)");
  const int K = static_cast<int>(fit.rows.size());
  const std::vector<double> lpos = cumulative(fit.rows);
  const double d_up = lpos.back();
  std::vector<Vec2> layer_bottom(iT + 1);
  std::vector<std::vector<double>> lt(iT + 1, std::vector<double>(K + 1));
  for (int i = 0; i <= iT; ++i) {
    layer_bottom[i] = tread_top[i] - Vec2(0.0, d_up);
    for (int j = 0; j <= K; ++j) lt[i][j] = 1.0 - lpos[K - j] / d_up;
  }
  const Grid layer = column_block(layer_bottom, tread_top, lt);

  // Below the layer a row of 2D 3-to-1 transitions merges the narrow cells (the fine
  // band's), so that the core and the web do not inherit them.
  std::vector<double> widths(iT);
  for (int i = 0; i < iT; ++i) widths[i] = (layer_bottom[i + 1] - layer_bottom[i]).norm();
  const double t_merge = std::max(fit.rows.back() * z.ratio, fit.rows.back());
  const MergeRow merge =
      merge_row(layer_bottom, triple_starts(widths, h, std::vector<char>(iT + 1, 0), false), t_merge, kInnerFraction);

  // Core: from the merge row down to the rim underside; underside nodes below the
  // core-top nodes, the web faces made nodes (at least two cells across the web).
  const std::vector<Vec2>& core_top = merge.bottom;
  const int nc = static_cast<int>(core_top.size()) - 1;
  if (core_top.front().y() - r_in < fit.rows.back()) {
    throw MeshError("internal: wheel section: no core row under the fitted running-surface layer");
  }
  std::vector<double> ux(nc + 1);
  for (int i = 0; i <= nc; ++i) ux[i] = core_top[i].x();
  int ilo = 1, ihi = 1;
  for (int i = 1; i < nc; ++i) {
    if (std::abs(ux[i] - g.web_lo) < std::abs(ux[ilo] - g.web_lo)) ilo = i;
    if (std::abs(ux[i] - g.web_hi) < std::abs(ux[ihi] - g.web_hi)) ihi = i;
  }
  ihi = std::max(ihi, ilo + 2);
  if (ihi >= nc) throw MeshError("wheel section: too few cells along the tread for the rim underside and the web");
  std::vector<Vec2> under(nc + 1);
  for (int i = 0; i <= nc; ++i) {
    double a;
    if (i <= ilo) a = a0 + (ux[i] - a0) * (g.web_lo - a0) / (ux[ilo] - a0);
    else if (i <= ihi) a = g.web_lo + (g.web_hi - g.web_lo) * (i - ilo) / (ihi - ilo);
    else a = g.web_hi + (ux[i] - ux[ihi]) * (aT - g.web_hi) / (aT - ux[ihi]);
    under[i] = Vec2(a, r_in);
  }
  under.front() = Vec2(a0, r_in);
  under.back() = Vec2(aT, r_in);
  const double first_core = std::min(t_merge * z.ratio, std::max(h, t_merge));
  int n_core = 1;
  for (const Vec2& e : {core_top.front(), core_top.back()}) {
    n_core = std::max(n_core, column_cell_count(e.y() - r_in, first_core, 0, z.ratio, std::max(h, first_core)));
  }
  auto column_down = [&](const Vec2& bottom, const Vec2& upper) {  // bottom -> upper, cells growing downward
    const std::vector<double> pos = cumulative(column_cells(upper.y() - bottom.y(), n_core, first_core, 0, z.ratio));
    std::vector<Vec2> p(n_core + 1);
    for (int j = 0; j <= n_core; ++j) p[j] = Vec2(bottom.x(), upper.y() - pos[n_core - j]);
    p.front() = bottom;
    p.back() = upper;
    return p;
  };
  const std::vector<Vec2> core_left = column_down(under.front(), core_top.front());
  const std::vector<Vec2> core_right = column_down(under.back(), core_top.back());
  const Grid core = tfi_block(under, core_top, core_left, core_right);

  // Flange region: the outline from T over the flange to the back face, as a skin
  // triangle (skin under the outline, strip along the back face, core; no block corner
  // on the smooth outline) over the stacked right sides of core, merge row and layer.
  SkinTriangle fl;
  if (flange) {
    std::vector<Vec2> split = core_right;
    for (int j = 0; j <= K; ++j) split.push_back(layer.back()[j]);
    SkinTriangleInput in;
    in.outline.assign(top.begin() + iT, top.end());
    in.J = Vec2(a1, r_in);
    in.split = split;
    in.skin_rows = std::max(1, static_cast<int>(std::lround(z.fine_depth / z.fine)));
    const Vec2 d = split.front();
    in.base = [d](int cells, const Vec2& end) { return segment_points(d, end, uniform_fractions(cells)); };
    fl = skin_triangle(in);
  }

  // Web plate rows under the web's underside nodes.
  const std::vector<Vec2> web_top(under.begin() + ilo, under.begin() + ihi + 1);
  const int n_rows = static_cast<int>(web_rows.size()) - 1;
  std::vector<double> frac(n_rows + 1);
  for (int k = 0; k <= n_rows; ++k) frac[k] = (web_rows[k] - web_rows[0]) / (web_rows.back() - web_rows[0]);
  std::vector<Vec2> web_bottom(web_top.size());
  for (std::size_t j = 0; j < web_top.size(); ++j) web_bottom[j] = Vec2(web_top[j].x(), web_rows.front());
  const Grid web = column_block(web_bottom, web_top, std::vector<std::vector<double>>(web_top.size(), frac));

  // Hub below the web and beside it.
  const int nh0 = cells_for(g.web_lo - g.hub_lo, h), nh2 = cells_for(g.hub_hi - g.web_hi, h);
  const std::vector<Vec2> hub_top =
      join({horizontal(g.hub_lo, g.web_lo, g.hub_outer_radius, nh0), web_bottom,
            horizontal(g.web_hi, g.hub_hi, g.hub_outer_radius, nh2)});
  std::vector<Vec2> bore(hub_top.size());
  for (std::size_t j = 0; j < hub_top.size(); ++j) bore[j] = Vec2(hub_top[j].x(), g.bore_radius);
  const int n_hr = std::max(2, cells_for(g.hub_outer_radius - g.bore_radius, h));
  std::vector<double> hub_frac(n_hr + 1);
  for (int k = 0; k <= n_hr; ++k) hub_frac[k] = static_cast<double>(k) / n_hr;
  const Grid hub = column_block(bore, hub_top, std::vector<std::vector<double>>(hub_top.size(), hub_frac));

  SectionBuilder b;
  const EdgeTag back_side = flange ? EdgeTag::None : EdgeTag::BackFace;
  b.add(layer, kRim, {{}, Tags(K, back_side), Tags(iT, EdgeTag::Tread), Tags(K, EdgeTag::FrontFace)}, {0, 0});
  for (std::size_t q = 0; q < merge.quads.size(); ++q) {
    b.add_quad(merge.quads[q], kRim,
               {EdgeTag::None, merge.ends[q][1] ? back_side : EdgeTag::None, EdgeTag::None,
                merge.ends[q][0] ? EdgeTag::FrontFace : EdgeTag::None},
               K);
  }
  Tags under_tags;
  for (int i = 0; i < nc; ++i) under_tags.push_back(i >= ilo && i < ihi ? EdgeTag::None : EdgeTag::RimUnderside);
  b.add(core, kRim, {under_tags, Tags(n_core, back_side), {}, Tags(n_core, EdgeTag::FrontFace)}, {K + 1});
  if (flange) {
    // Depth rows continue the split's (the layer's at T); skin and core columns
    // continue the tread's outline cells.
    const std::size_t beta = fl.skin[0].size() - 1, n_strip = fl.strip.size() - 1, gamma = fl.strip[0].size() - 1;
    const int rows_above = static_cast<int>(beta);
    b.add(fl.skin, kRim, {{}, {}, Tags(fl.skin.size() - 1, EdgeTag::Tread), {}}, {0, iT});
    b.add(fl.strip, kRim,
          {Tags(n_strip, EdgeTag::RimUnderside),
           concat({{EdgeTag::BackFace, static_cast<std::size_t>(fl.face_cells)}, {EdgeTag::Tread, gamma - fl.face_cells}}),
           {}, {}},
          {rows_above});
    b.add(fl.core, kRim, {Tags(fl.core.size() - 1, EdgeTag::RimUnderside), {}, {}, {}}, {rows_above, iT});
  }
  b.add(web, kWebPlate, {{}, Tags(n_rows, EdgeTag::WebFace), {}, Tags(n_rows, EdgeTag::WebFace)});
  b.add(hub, kHub,
        {Tags(hub_top.size() - 1, EdgeTag::Bore), Tags(n_hr, EdgeTag::HubSide),
         concat({{EdgeTag::HubTop, nh0}, {EdgeTag::None, web_top.size() - 1}, {EdgeTag::HubTop, nh2}}),
         Tags(n_hr, EdgeTag::HubSide)});
  SectionMesh out = b.take();
  out.layer_path_rows = fit.path_rows;
  // Smooth core and flange only: the layer and the merge row keep their row sizes,
  // web and hub nodes stay on their rows.
  std::vector<bool> frozen(out.nodes.size(), false);
  for (std::size_t q = 0; q < out.quads.size(); ++q) {
    const int row = out.quad_depth_row[q];
    if (out.quad_block[q] != kRim || (row >= 0 && row <= K)) for (int n : out.quads[q]) frozen[n] = true;
  }
  smooth_section(out, frozen, 20);
  return out;
}

}  // namespace rw::mesh
