#include "mesh/transition_templates.hpp"

#include <algorithm>
#include <cmath>

namespace rw::mesh {

std::vector<TemplateHex> template_hexes(const QuadLevels& ql) {
  const int k = ql.k;
  std::vector<TemplateHex> out;
  if (ql.kind == QuadLevels::Kind::Edge) {
    // Rungs r = 0, 1 join coarse corner cn[r] to fine corner fn[r]; the 2D template
    // in the (s, rung) plane, extruded across the quad.
    const int cn[2] = {k, (k + 1) % 4}, fn[2] = {(k + 3) % 4, (k + 2) % 4};
    enum { A, B, C, D, E, F, P, Q };
    std::array<std::array<std::pair<int, int>, 8>, 2> t;
    for (int r = 0; r < 2; ++r) {
      t[r] = {{{cn[r], 0}, {cn[r], 3}, {fn[r], 3}, {fn[r], 0}, {fn[r], 1}, {fn[r], 2}, {4 + cn[r], 1}, {4 + cn[r], 2}}};
    }
    static constexpr int kQuads[4][4] = {{A, P, E, D}, {P, Q, F, E}, {Q, B, C, F}, {A, B, Q, P}};
    for (const auto& p : kQuads) {
      out.push_back({t[1][p[0]], t[1][p[1]], t[1][p[2]], t[1][p[3]], t[0][p[0]], t[0][p[1]], t[0][p[2]], t[0][p[3]]});
    }
  } else if (ql.kind == QuadLevels::Kind::Corner) {
    // Fine corner nf, its neighbours r1 (next) and r2 (previous), opposite corner cc.
    const int nf = k, r1 = (k + 1) % 4, cc = (k + 2) % 4, r2 = (k + 3) % 4;
    const std::pair<int, int> P1{4 + r1, 1}, Q1{4 + r1, 2}, P2{4 + r2, 1}, Q2{4 + r2, 2}, M1{kDiagonalPoint, 1},
        M2{kDiagonalPoint, 2}, C0{cc, 0}, C3{cc, 3}, R10{r1, 0}, R13{r1, 3}, R20{r2, 0}, R23{r2, 3}, N0{nf, 0},
        N1{nf, 1}, N2{nf, 2}, N3{nf, 3};
    out.push_back({M1, P2, N1, P1, M2, Q2, N2, Q1});
    out.push_back({C0, R20, N0, R10, M1, P2, N1, P1});
    out.push_back({M2, Q2, N2, Q1, C3, R23, N3, R13});
    out.push_back({C0, C3, M2, M1, R10, R13, Q1, P1});
    out.push_back({R20, R23, Q2, P2, C0, C3, M2, M1});
  }
  return out;
}

int rung_fine_corner(const QuadLevels& ql, int i) {
  if (ql.kind == QuadLevels::Kind::Corner) return ql.k;
  return i == ql.k ? (ql.k + 3) % 4 : (ql.k + 2) % 4;
}

double rung_fraction(double rung_length, double h, double min_gap) {
  const double f = std::max(h / rung_length, kMinInnerFraction);
  if (f <= kInnerFraction) return f;
  return std::clamp(1 - 1.3 * min_gap / rung_length, kInnerFraction, std::min(f, kMaxInnerFraction));
}

double sweep_length(const PlaceFn& place, const Vec2& p, double ds) {
  const auto a = place(p, 0.0), b = place(p, ds);
  return std::hypot(b[0] - a[0], b[1] - a[1], b[2] - a[2]);
}

double rung_fraction_at(const PlaceFn& place, const Vec2& coarse, const Vec2& fine, double ds, double min_gap) {
  return rung_fraction((fine - coarse).norm(), sweep_length(place, 0.5 * (coarse + fine), ds), min_gap);
}

std::array<Vec2, 9> template_points(const std::array<Vec2, 4>& c, const QuadLevels& ql, const std::array<double, 4>& f) {
  std::array<Vec2, 9> p;
  for (auto& v : p) v = Vec2::Zero();
  for (int i = 0; i < 4; ++i) p[i] = c[i];
  const int k = ql.k;
  if (ql.kind == QuadLevels::Kind::Edge) {
    const int c0 = k, c1 = (k + 1) % 4;
    p[4 + c0] = c[c0] + f[c0] * (c[(k + 3) % 4] - c[c0]);
    p[4 + c1] = c[c1] + f[c1] * (c[(k + 2) % 4] - c[c1]);
  } else if (ql.kind == QuadLevels::Kind::Corner) {
    const int nf = k, r1 = (k + 1) % 4, cc = (k + 2) % 4, r2 = (k + 3) % 4;
    p[4 + r1] = c[r1] + f[r1] * (c[nf] - c[r1]);
    p[4 + r2] = c[r2] + f[r2] * (c[nf] - c[r2]);
    // Bilinear point (u, v) = (f[r2], f[r1]) with cc = (0, 0), r1 = (1, 0), r2 = (0, 1):
    // the corners of the inner hexahedron lie on the rung points' coordinate lines.
    const double u = f[r2], v = f[r1];
    p[kDiagonalPoint] = (1 - u) * (1 - v) * c[cc] + u * (1 - v) * c[r1] + (1 - u) * v * c[r2] + u * v * c[nf];
  }
  return p;
}

}  // namespace rw::mesh
