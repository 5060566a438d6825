#include "mesh/rail_section_mesh.hpp"

#include "mesh/grading.hpp"
#include "mesh/mesh_error.hpp"
#include "mesh/skin_triangle.hpp"

#include <algorithm>
#include <cmath>

namespace rw::mesh {
namespace {

using Tags = std::vector<EdgeTag>;

Tags repeat(EdgeTag t, std::size_t n) { return Tags(n, t); }

Tags concat(std::initializer_list<Tags> parts) {
  Tags out;
  for (const Tags& p : parts) out.insert(out.end(), p.begin(), p.end());
  return out;
}

// Splits `total` cells over pieces proportionally to their lengths (>= 1 each),
// giving leftover cells to the largest remainders (ties: first piece).
std::vector<int> split_counts(int total, const std::vector<double>& lengths) {
  const int n = static_cast<int>(lengths.size());
  const int spare = total - n;
  if (spare < 0) throw MeshError("rail section: too few cells across the head for its outline pieces");
  double sum = 0;
  for (double l : lengths) sum += l;
  std::vector<int> c(n, 1);
  std::vector<double> rem(n);
  int given = 0;
  for (int k = 0; k < n; ++k) {
    const double exact = spare * lengths[k] / sum;
    c[k] += static_cast<int>(std::floor(exact));
    given += static_cast<int>(std::floor(exact));
    rem[k] = exact - std::floor(exact);
  }
  std::vector<int> order(n);
  for (int k = 0; k < n; ++k) order[k] = k;
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return rem[a] > rem[b]; });
  for (int k = 0; given < spare; ++k, ++given) ++c[order[k % n]];
  return c;
}

int cells_for(double length, double size) { return std::max(1, static_cast<int>(std::ceil(length / size - 1e-9))); }

Vec2 lerp_at_v(const Vec2& a, const Vec2& b, double v) {
  const double t = (v - a.x()) / (b.x() - a.x());
  return a + t * (b - a);
}

// Uniform points on the arc-length range [s0, s1] of a path.
std::vector<Vec2> points_between(const Path2D& path, double s0, double s1, int cells) {
  std::vector<double> s(cells + 1);
  for (int k = 0; k <= cells; ++k) s[k] = s0 + (s1 - s0) * k / cells;
  std::vector<Vec2> p = points_at(path, s);
  p.front() = path.at(s0);
  p.back() = path.at(s1);
  return p;
}

Vec2 mirror(const Vec2& p) { return Vec2(-p.x(), p.y()); }
std::vector<Vec2> mirror(const std::vector<Vec2>& p) {
  std::vector<Vec2> m(p.size());
  for (std::size_t k = 0; k < p.size(); ++k) m[k] = mirror(p[k]);
  return m;
}
// Mirrored grid with reversed i, so that its quads stay counter-clockwise.
Grid mirror(const Grid& g) {
  Grid m(g.size());
  for (std::size_t i = 0; i < g.size(); ++i) m[g.size() - 1 - i] = mirror(g[i]);
  return m;
}

}  // namespace

SectionMesh mesh_rail_section(const RailSection& s, const SectionSizing& z) {
  const RailSide& L = s.side[0];
  const RailSide& R = s.side[1];
  const double h = z.max;

  // Head split lines (v = c) and their points on the jaw lines (D): outside the fine
  // band, at least a fifth of the way from the fillet to the jaw corner.
  double band_lo = std::max(z.band_lo, s.side[0].side_top.x()), band_hi = std::min(z.band_hi, s.side[1].side_top.x());
  double c[2];
  Vec2 D[2];
  for (int k = 0; k < 2; ++k) {
    const RailSide& sd = s.side[k];
    const double sg = k == 0 ? -1.0 : 1.0;
    const double base = sd.jaw_fillet_start.x() + 0.2 * (sd.jaw_corner.x() - sd.jaw_fillet_start.x());
    const double band_edge = (k == 0 ? band_lo : band_hi) + sg * z.fine;
    // At most this far out: the head-side blocks keep half of the jaw line; a wider
    // fine band is cut there (the head sides still get the fine skin rows).
    const double limit = sd.jaw_corner.x() - sg * 0.5 * std::abs(sd.jaw_corner.x() - sd.jaw_fillet_start.x());
    c[k] = sg * std::min(std::max(sg * base, sg * band_edge), sg * limit);
    D[k] = lerp_at_v(sd.jaw_corner, sd.jaw_fillet_start, c[k]);
  }
  const double sA0 = s.crown.arclength_at_u(c[0]), sA1 = s.crown.arclength_at_u(c[1]);
  band_lo = std::max(band_lo, c[0]);
  band_hi = std::min(band_hi, c[1]);
  SizeField crown_field;
  crown_field.zones = {{s.crown.arclength_at_u(band_lo), s.crown.arclength_at_u(band_hi), z.fine}};
  crown_field.max_size = h;
  crown_field.ratio = z.ratio;
  std::vector<double> s_crown =
      graded_nodes(0.0, s.crown.length(), crown_field, {sA0, sA1, s.crown.arclength_at_u(z.contact)});
  // The head centre needs >= 7 cells (jaws, fillet halves, a 2-cell neck, jaws).
  {
    const auto a0 = std::find(s_crown.begin(), s_crown.end(), sA0), a1 = std::find(s_crown.begin(), s_crown.end(), sA1);
    if (a1 - a0 < 7) {
      std::vector<double> out(s_crown.begin(), a0);
      for (int k = 0; k <= 7; ++k) out.push_back(sA0 + (sA1 - sA0) * k / 7);
      out.back() = sA1;
      out.insert(out.end(), a1 + 1, s_crown.end());
      s_crown = out;
    }
  }
  const std::vector<Vec2> crown_pts = points_at(s.crown, s_crown);
  const auto iA0 = std::find(s_crown.begin(), s_crown.end(), sA0) - s_crown.begin();
  const auto iA1 = std::find(s_crown.begin(), s_crown.end(), sA1) - s_crown.begin();
  const std::vector<Vec2> top_left(crown_pts.begin(), crown_pts.begin() + iA0 + 1);
  const std::vector<Vec2> top_centre(crown_pts.begin() + iA0, crown_pts.begin() + iA1 + 1);
  const std::vector<Vec2> top_right(crown_pts.begin() + iA1, crown_pts.end());
  const int n_top = static_cast<int>(top_centre.size()) - 1;

  // Head centre bottom: jaw, outer half of the head-web fillet, then straight across
  // between the fillet midpoints (the web block takes the inner fillet halves). The
  // cells are spread evenly over the whole bottom (no skewed cells in the head).
  const Path2D jaw0 = line_path(D[0], L.jaw_fillet_start), jaw1 = line_path(R.jaw_fillet_start, D[1]);
  const double hf0 = L.head_fillet.length() / 2, hf1 = R.head_fillet.length() / 2;
  const Vec2 fm0 = L.head_fillet.at(hf0), fm1 = R.head_fillet.at(hf1);
  const double neck_len = (fm1 - fm0).norm();
  std::vector<int> nb = split_counts(n_top, {jaw0.length(), hf0, neck_len, hf1, jaw1.length()});
  if (nb[2] < 2) nb = split_counts(n_top - 2, {jaw0.length(), hf0, hf1, jaw1.length()}), nb.insert(nb.begin() + 2, 2);
  const int n_web = nb[2];
  nb.erase(nb.begin() + 2);
  const std::vector<Vec2> fillet_out0 = points_between(L.head_fillet, 0.0, hf0, nb[1]);
  const std::vector<Vec2> fillet_out1 = reversed(points_between(R.head_fillet, 0.0, hf1, nb[2]));
  const std::vector<Vec2> neck_top = points_uniform(line_path(fillet_out0.back(), fillet_out1.front()), n_web);
  const std::vector<Vec2> bottom_centre =
      join({points_uniform(jaw0, nb[0]), fillet_out0, neck_top, fillet_out1, points_uniform(jaw1, nb[3])});
  const Tags bottom_centre_tags = concat({repeat(EdgeTag::Jaw, nb[0]), repeat(EdgeTag::HeadFillet, nb[1]),
                                          repeat(EdgeTag::None, n_web), repeat(EdgeTag::HeadFillet, nb[2]),
                                          repeat(EdgeTag::Jaw, nb[3])});

  // Head centre, upper part: the running-surface layer (the same row sizes in every
  // column, measured down the vertical columns from the crown), fitted to the
  // shallowest column with room for one more row of its last row's size below.
  double room = 1e300;
  for (int i = 0; i <= n_top; ++i) room = std::min(room, top_centre[i].y() - bottom_centre[i].y());
  const SurfaceLayer fit = z.layer.fitted(room, 1.0, "rail section (head centre)");
  const int n_up = static_cast<int>(fit.rows.size());
  const std::vector<double> lpos = cumulative(fit.rows);
  const double d_up = lpos.back();
  std::vector<Vec2> mid(n_top + 1);
  std::vector<std::vector<double>> t(n_top + 1, std::vector<double>(n_up + 1));
  for (int i = 0; i <= n_top; ++i) {
    mid[i] = top_centre[i] - Vec2(0.0, d_up);
    for (int j = 0; j <= n_up; ++j) t[i][j] = 1.0 - lpos[n_up - j] / d_up;
  }
  const Grid head_upper = column_block(mid, top_centre, t);
  // Lower part: TFI down to the jaw, fillet halves and neck; split lines graded on
  // from the layer's last row.
  const double last_cell = fit.rows.back(), first_low = std::min(last_cell * z.ratio, std::max(h, last_cell));
  int n_low = 1;
  for (int k = 0; k < 2; ++k) {
    const double len = (k == 0 ? mid.front() : mid.back()).y() - D[k].y();
    n_low = std::max(n_low, column_cell_count(len, first_low, 0, z.ratio, std::max(h, first_low)));
  }
  auto split_lower = [&](const Vec2& d, const Vec2& top) {
    const std::vector<double> pos = cumulative(column_cells(top.y() - d.y(), n_low, first_low, 0, z.ratio));
    std::vector<Vec2> p(n_low + 1);
    for (int j = 0; j <= n_low; ++j) p[j] = Vec2(d.x(), top.y() - pos[n_low - j]);
    p.front() = d;
    p.back() = top;
    return p;
  };
  const std::vector<Vec2> low_left = split_lower(D[0], mid.front()), low_right = split_lower(D[1], mid.back());
  const Grid head_lower = tfi_block(bottom_centre, mid, low_left, low_right);
  const int n_v = n_low + n_up;
  std::vector<Vec2> split_left, split_right;  // D -> A
  for (int j = 0; j <= n_low; ++j) { split_left.push_back(head_lower.front()[j]); split_right.push_back(head_lower.back()[j]); }
  for (int j = 1; j <= n_up; ++j) { split_left.push_back(head_upper.front()[j]); split_right.push_back(head_upper.back()[j]); }

  // Head sides: skin, side strip and core on each side (left built mirrored). The
  // skin takes the top rows of the split line down to about the fine depth.
  auto skin_rows = [&](const std::vector<Vec2>& split) {
    int rows = 1;
    while (rows + 1 < n_v && (split.back() - split[n_v - rows - 1]).norm() <= std::max(z.fine_depth, z.fine) * 1.01) ++rows;
    return rows;
  };
  auto side = [&](const std::vector<Vec2>& crown_a_st, const std::vector<Vec2>& split, const Vec2& jaw_corner) {
    SkinTriangleInput in;
    in.outline = crown_a_st;
    in.J = jaw_corner;
    in.split = split;
    in.skin_rows = std::min(skin_rows(split), n_up);
    const Vec2 d = split.front();
    in.base = [d](int cells, const Vec2& end) { return segment_points(d, end, uniform_fractions(cells)); };
    return skin_triangle(in);
  };
  const SkinTriangle right = side(top_right, split_right, R.jaw_corner);
  const SkinTriangle left_m = side(mirror(reversed(top_left)), mirror(split_left), mirror(L.jaw_corner));

  // Web: between the fillet midpoints of the head and of the foot, fillet halves and
  // web faces on its sides.
  const double ff0 = L.foot_fillet.length() / 2, ff1 = R.foot_fillet.length() / 2;
  // Web side edges: the inner half of the foot fillet, the web face, the inner half of
  // the head fillet, with nodes at both fillet-web tangent points.
  const double l_web = (L.web_top - L.web_bottom).norm();
  const int n_face = std::max(1, cells_for(l_web, h));
  const int n_ff = std::max(1, cells_for(std::max(ff0, ff1), h)), n_hf = std::max(1, cells_for(std::max(hf0, hf1), h));
  const int n_wv = n_ff + n_face + n_hf;
  auto web_edge = [&](const RailSide& sd, double ffh, double hfh) {
    const std::vector<Vec2> foot_half = reversed(points_between(sd.foot_fillet, 0.0, ffh, n_ff));  // midpoint -> web
    const std::vector<Vec2> face = segment_points(sd.web_bottom, sd.web_top, uniform_fractions(n_face));
    const double lh = sd.head_fillet.length();
    const std::vector<Vec2> head_half = reversed(points_between(sd.head_fillet, hfh, lh, n_hf));  // web -> midpoint
    return join({foot_half, face, head_half});
  };
  const std::vector<Vec2> web_left = web_edge(L, ff0, hf0), web_right = web_edge(R, ff1, hf1);
  const std::vector<Vec2> neck_bottom = points_uniform(line_path(web_left.front(), web_right.front()), n_web);
  const Grid web = tfi_block(neck_bottom, neck_top, web_left, web_right);

  // Foot centre: foot lines and outer foot-fillet halves over the web, vertical columns.
  double cf[2];
  Vec2 G[2];
  for (int k = 0; k < 2; ++k) {
    const RailSide& sd = s.side[k];
    cf[k] = sd.foot_fillet_end.x() + 0.25 * (sd.edge_top_start.x() - sd.foot_fillet_end.x());
    G[k] = lerp_at_v(sd.foot_fillet_end, sd.edge_top_start, cf[k]);
  }
  const Path2D fl0 = line_path(G[0], L.foot_fillet_end), fl1 = line_path(R.foot_fillet_end, G[1]);
  const int nq[4] = {cells_for(fl0.length(), h), std::max(1, cells_for(ff0, h)), std::max(1, cells_for(ff1, h)),
                     cells_for(fl1.length(), h)};
  const std::vector<Vec2> ffo0 = reversed(points_between(L.foot_fillet, ff0, 2 * ff0, nq[1]));
  const std::vector<Vec2> ffo1 = points_between(R.foot_fillet, ff1, 2 * ff1, nq[2]);
  const std::vector<Vec2> foot_top = join({points_uniform(fl0, nq[0]), ffo0, neck_bottom, ffo1, points_uniform(fl1, nq[3])});
  const Tags foot_top_tags = concat({repeat(EdgeTag::FootTop, nq[0]), repeat(EdgeTag::FootFillet, nq[1]),
                                     repeat(EdgeTag::None, n_web), repeat(EdgeTag::FootFillet, nq[2]),
                                     repeat(EdgeTag::FootTop, nq[3])});
  std::vector<Vec2> foot_bottom(foot_top.size());
  for (std::size_t i = 0; i < foot_top.size(); ++i) foot_bottom[i] = Vec2(foot_top[i].x(), 0.0);
  double longest = 0;
  for (std::size_t i = 0; i < foot_top.size(); ++i) longest = std::max(longest, foot_top[i].y());
  const int n_fv = std::max(2, cells_for(longest, h));
  const Grid foot_centre = column_block(foot_bottom, foot_top,
                                        std::vector<std::vector<double>>(foot_top.size(), uniform_fractions(n_fv)));
  std::vector<Vec2> fsplit_left(n_fv + 1), fsplit_right(n_fv + 1);
  for (int j = 0; j <= n_fv; ++j) {
    fsplit_left[j] = foot_centre.front()[j];
    fsplit_right[j] = foot_centre.back()[j];
  }

  // Foot wings: TFI between the foot bottom, the foot top line, the edge and the split.
  const Path2D wing_top0 = line_path(L.edge_top_start, G[0]), wing_top1 = line_path(G[1], R.edge_top_start);
  const std::vector<Vec2> wt0 = points_uniform(wing_top0, std::max(2, cells_for(wing_top0.length(), h)));
  const std::vector<Vec2> wt1 = points_uniform(wing_top1, std::max(2, cells_for(wing_top1.length(), h)));
  const std::vector<Vec2> wb0 = points_at_fractions(line_path(L.bottom_start, Vec2(cf[0], 0.0)), chord_fractions(wt0));
  const std::vector<Vec2> wb1 = points_at_fractions(line_path(Vec2(cf[1], 0.0), R.bottom_start), chord_fractions(wt1));
  const Grid foot_left = tfi_block(wb0, wt0, points_uniform(L.foot_edge, n_fv, true), fsplit_left);
  const Grid foot_right = tfi_block(wb1, wt1, fsplit_right, points_uniform(R.foot_edge, n_fv, true));

  SectionBuilder b;
  b.add(head_upper, kHeadCentre, {{}, {}, repeat(EdgeTag::Crown, n_top), {}}, {0});
  b.add(head_lower, kHeadCentre, {bottom_centre_tags, {}, {}, {}}, {n_up});
  // Side blocks (right side orientation; the mirrored left side has i reversed, which
  // swaps its left and right sides).
  auto add_side = [&](const SkinTriangle& st, int block, bool mirrored) {
    const std::size_t na = st.skin.size() - 1, nb_jaw = st.strip.size() - 1, nr = st.strip[0].size() - 1;
    Tags side_tags = concat({repeat(EdgeTag::HeadSide, static_cast<std::size_t>(st.face_cells)),
                             repeat(EdgeTag::Crown, nr - st.face_cells)});
    // Depth rows continue the split line's: skin rows from the crown, then the core
    // and the strip.
    const int beta = static_cast<int>(st.skin[0].size()) - 1;
    b.add(mirrored ? mirror(st.skin) : st.skin, block, {{}, {}, repeat(EdgeTag::Crown, na), {}}, {0});
    if (mirrored) b.add(mirror(st.strip), block, {repeat(EdgeTag::Jaw, nb_jaw), {}, {}, side_tags}, {beta});
    else b.add(st.strip, block, {repeat(EdgeTag::Jaw, nb_jaw), side_tags, {}, {}}, {beta});
    b.add(mirrored ? mirror(st.core) : st.core, block, {repeat(EdgeTag::Jaw, st.core.size() - 1), {}, {}, {}}, {beta});
  };
  add_side(right, kHeadRight, false);
  add_side(left_m, kHeadLeft, true);
  b.add(web, kWeb, {{}, repeat(EdgeTag::Web, n_wv), {}, repeat(EdgeTag::Web, n_wv)});
  b.add(foot_centre, kFootCentre, {repeat(EdgeTag::FootBottom, foot_top.size() - 1), {}, foot_top_tags, {}});
  b.add(foot_left, kFootLeft,
        {repeat(EdgeTag::FootBottom, wt0.size() - 1), {}, repeat(EdgeTag::FootTop, wt0.size() - 1),
         repeat(EdgeTag::FootEdge, n_fv)});
  b.add(foot_right, kFootRight,
        {repeat(EdgeTag::FootBottom, wt1.size() - 1), repeat(EdgeTag::FootEdge, n_fv),
         repeat(EdgeTag::FootTop, wt1.size() - 1), {}});
  // The layer keeps its row sizes: smoothing moves the other nodes only.
  std::vector<bool> frozen;
  for (const auto& col : head_upper) {
    for (const Vec2& p : col) {
      const int n = b.node(p);
      if (static_cast<int>(frozen.size()) <= n) frozen.resize(n + 1, false);
      frozen[n] = true;
    }
  }
  SectionMesh mesh = b.take();
  mesh.layer_path_rows = fit.path_rows;
  smooth_section(mesh, frozen, 20);
  return mesh;
}

}  // namespace rw::mesh
