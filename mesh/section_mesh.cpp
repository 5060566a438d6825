#include "mesh/section_mesh.hpp"

#include <algorithm>
#include <cmath>
#include <map>

namespace rw::mesh {

Vec2 quad_centroid(const SectionMesh& m, int q) {
  Vec2 c = Vec2::Zero();
  for (int n : m.quads[q]) c += 0.25 * m.nodes[n];
  return c;
}

double quad_area(const SectionMesh& m, int q) {
  const auto& n = m.quads[q];
  const Vec2 d1 = m.nodes[n[2]] - m.nodes[n[0]], d2 = m.nodes[n[3]] - m.nodes[n[1]];
  return 0.5 * (d1.x() * d2.y() - d1.y() * d2.x());
}

int SectionBuilder::node(const Vec2& p) {
  constexpr double kTol = 1e-9;
  const std::int64_t a = std::llround(p.x() / kTol), b = std::llround(p.y() / kTol);
  for (std::int64_t da = -1; da <= 1; ++da) {
    for (std::int64_t db = -1; db <= 1; ++db) {
      const auto it = ids_.find(Key{a + da, b + db});
      if (it != ids_.end() && (mesh_.nodes[it->second] - p).norm() < kTol) return it->second;
    }
  }
  const int id = static_cast<int>(mesh_.nodes.size());
  ids_.emplace(Key{a, b}, id);
  mesh_.nodes.push_back(p);
  return id;
}

void SectionBuilder::add(const Grid& g, int block, const SideTags& tags, SectionLayering layering) {
  const int ni = static_cast<int>(g.size()) - 1, nj = static_cast<int>(g[0].size()) - 1;
  std::vector<std::vector<int>> id(ni + 1, std::vector<int>(nj + 1));
  for (int i = 0; i <= ni; ++i)
    for (int j = 0; j <= nj; ++j) id[i][j] = node(g[i][j]);
  auto tag_of = [](const std::vector<EdgeTag>& v, int k) { return v.empty() ? EdgeTag::None : v[k]; };
  for (int i = 0; i < ni; ++i) {
    for (int j = 0; j < nj; ++j) {
      const int q = static_cast<int>(mesh_.quads.size());
      mesh_.quads.push_back({id[i][j], id[i + 1][j], id[i + 1][j + 1], id[i][j + 1]});
      mesh_.quad_block.push_back(block);
      mesh_.quad_depth_row.push_back(layering.rows_above < 0 ? -1 : layering.rows_above + (nj - 1 - j));
      mesh_.quad_column.push_back(layering.rows_above < 0 || layering.col0 < 0 ? -1 : layering.col0 + i);
      const EdgeTag t[4] = {j == 0 ? tag_of(tags.bottom, i) : EdgeTag::None,
                            i == ni - 1 ? tag_of(tags.right, j) : EdgeTag::None,
                            j == nj - 1 ? tag_of(tags.top, i) : EdgeTag::None,
                            i == 0 ? tag_of(tags.left, j) : EdgeTag::None};
      for (int e = 0; e < 4; ++e) {
        if (t[e] != EdgeTag::None) mesh_.edges.push_back({q, e, t[e]});
      }
    }
  }
}

void SectionBuilder::add_quad(const std::array<Vec2, 4>& p, int block, const std::array<EdgeTag, 4>& tags,
                              int depth_row) {
  const int q = static_cast<int>(mesh_.quads.size());
  mesh_.quads.push_back({node(p[0]), node(p[1]), node(p[2]), node(p[3])});
  mesh_.quad_block.push_back(block);
  mesh_.quad_depth_row.push_back(depth_row);
  mesh_.quad_column.push_back(-1);
  for (int e = 0; e < 4; ++e) {
    if (tags[e] != EdgeTag::None) mesh_.edges.push_back({q, e, tags[e]});
  }
}

MergeRow merge_row(const std::vector<Vec2>& top, const std::vector<char>& merge_start, double height,
                   double inner_fraction) {
  MergeRow r;
  const Vec2 down(0.0, -height);
  const int n = static_cast<int>(top.size()) - 1;
  r.bottom.push_back(top[0] + down);
  for (int c = 0; c < n;) {
    const bool merged = merge_start[c] && c + 3 <= n;
    const int next = c + (merged ? 3 : 1);
    const Vec2 A = r.bottom.back(), B = top[next] + down;
    r.bottom.push_back(B);
    const bool first = c == 0, last = next == n;
    if (!merged) {
      r.quads.push_back({A, B, top[next], top[c]});
      r.ends.push_back({first, last});
    } else {
      const Vec2 P = top[c + 1] + (1 - inner_fraction) * down, Q = top[c + 2] + (1 - inner_fraction) * down;
      const Vec2 D = top[c], E = top[c + 1], F = top[c + 2], C = top[c + 3];
      r.quads.push_back({A, P, E, D});
      r.ends.push_back({first, false});
      r.quads.push_back({P, Q, F, E});
      r.ends.push_back({false, false});
      r.quads.push_back({Q, B, C, F});
      r.ends.push_back({false, last});
      r.quads.push_back({A, B, Q, P});
      r.ends.push_back({false, false});
    }
    c = next;
  }
  return r;
}

namespace {
// Smallest corner scaled Jacobian and height (area / longest edge) of a quad, with
// node `moved` placed at `at`.
std::pair<double, double> quad_shape(const SectionMesh& m, const std::array<int, 4>& q, int moved, const Vec2& at) {
  auto pos = [&](int n) { return n == moved ? at : m.nodes[n]; };
  double worst = 1, area = 0, longest = 0;
  for (int k = 0; k < 4; ++k) {
    const Vec2 p = pos(q[k]), e1 = pos(q[(k + 1) % 4]) - p, e2 = pos(q[(k + 3) % 4]) - p;
    const double l = e1.norm() * e2.norm();
    worst = std::min(worst, l > 0 ? (e1.x() * e2.y() - e1.y() * e2.x()) / l : -1.0);
    area += 0.5 * (p.x() * pos(q[(k + 1) % 4]).y() - pos(q[(k + 1) % 4]).x() * p.y());
    longest = std::max(longest, e1.norm());
  }
  return {worst, longest > 0 ? area / longest : 0.0};
}
}  // namespace

void smooth_section(SectionMesh& m, const std::vector<bool>& frozen, int sweeps) {
  const std::size_t nn = m.nodes.size();
  std::vector<std::vector<int>> quads_of(nn), nbrs(nn);
  std::map<std::pair<int, int>, int> edge_use;
  for (std::size_t q = 0; q < m.quads.size(); ++q) {
    for (int k = 0; k < 4; ++k) {
      const int a = m.quads[q][k], b = m.quads[q][(k + 1) % 4];
      quads_of[a].push_back(static_cast<int>(q));
      nbrs[a].push_back(b);
      nbrs[b].push_back(a);
      ++edge_use[{std::min(a, b), std::max(a, b)}];
    }
  }
  std::vector<bool> fixed = frozen;
  fixed.resize(nn, false);
  for (const auto& [e, uses] : edge_use) {
    if (uses == 1) fixed[e.first] = fixed[e.second] = true;
  }
  for (int sweep = 0; sweep < sweeps; ++sweep) {
    for (std::size_t n = 0; n < nn; ++n) {
      if (fixed[n]) continue;
      std::vector<int>& nb = nbrs[n];
      std::sort(nb.begin(), nb.end());
      nb.erase(std::unique(nb.begin(), nb.end()), nb.end());
      Vec2 target = Vec2::Zero();
      for (int k : nb) target += m.nodes[k] / static_cast<double>(nb.size());
      double sj0 = 1, sj1 = 1, h0 = 1e300, h1 = 1e300;
      for (int q : quads_of[n]) {
        const auto [a0, b0] = quad_shape(m, m.quads[q], -1, Vec2::Zero());
        const auto [a1, b1] = quad_shape(m, m.quads[q], static_cast<int>(n), target);
        sj0 = std::min(sj0, a0);
        sj1 = std::min(sj1, a1);
        h0 = std::min(h0, b0);
        h1 = std::min(h1, b1);
      }
      // Better shaped, and no thinner: smoothing must not shrink the time step.
      if (sj1 > sj0 + 1e-6 && h1 >= h0) m.nodes[n] = target;
    }
  }
}

std::vector<double> chord_fractions(const std::vector<Vec2>& pts) {
  std::vector<double> f(pts.size(), 0.0);
  for (std::size_t k = 1; k < pts.size(); ++k) f[k] = f[k - 1] + (pts[k] - pts[k - 1]).norm();
  const double total = f.back();
  for (double& v : f) v = total > 0 ? v / total : 0.0;
  return f;
}

Grid tfi_block(const std::vector<Vec2>& bottom, const std::vector<Vec2>& top, const std::vector<Vec2>& left,
               const std::vector<Vec2>& right) {
  const int ni = static_cast<int>(bottom.size()) - 1, nj = static_cast<int>(left.size()) - 1;
  const std::vector<double> sb = chord_fractions(bottom), st = chord_fractions(top);
  const std::vector<double> sl = chord_fractions(left), sr = chord_fractions(right);
  const Vec2 p00 = bottom.front(), p10 = bottom.back(), p01 = top.front(), p11 = top.back();
  Grid g(ni + 1, std::vector<Vec2>(nj + 1));
  for (int i = 0; i <= ni; ++i) {
    for (int j = 0; j <= nj; ++j) {
      if (j == 0) { g[i][j] = bottom[i]; continue; }
      if (j == nj) { g[i][j] = top[i]; continue; }
      if (i == 0) { g[i][j] = left[j]; continue; }
      if (i == ni) { g[i][j] = right[j]; continue; }
      // Intersect the lines xi = sb + (st - sb) eta and eta = sl + (sr - sl) xi.
      const double db = st[i] - sb[i], dl = sr[j] - sl[j];
      const double xi = (sb[i] + db * sl[j]) / (1 - db * dl);
      const double eta = sl[j] + dl * xi;
      g[i][j] = (1 - eta) * bottom[i] + eta * top[i] + (1 - xi) * left[j] + xi * right[j] -
                ((1 - xi) * (1 - eta) * p00 + xi * (1 - eta) * p10 + (1 - xi) * eta * p01 + xi * eta * p11);
    }
  }
  return g;
}

std::vector<EdgeTag> reversed(std::vector<EdgeTag> t) {
  std::reverse(t.begin(), t.end());
  return t;
}

std::vector<Vec2> reversed(std::vector<Vec2> p) {
  std::reverse(p.begin(), p.end());
  return p;
}

Grid tfi_loop(const std::vector<Vec2>& e0, const std::vector<Vec2>& e1, const std::vector<Vec2>& e2,
              const std::vector<Vec2>& e3) {
  return tfi_block(e0, reversed(e2), reversed(e3), e1);
}

std::vector<Vec2> offset_inward(const std::vector<Vec2>& pts, double depth, const Vec2& start_dir, const Vec2& end_dir,
                                double blend) {
  const std::size_t n = pts.size();
  const std::vector<double> f = chord_fractions(pts);
  std::vector<Vec2> out(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 t = (pts[std::min(i + 1, n - 1)] - pts[i == 0 ? 0 : i - 1]).normalized();
    Vec2 d(t.y(), -t.x());
    const double ws = blend > 0 ? std::max(0.0, 1.0 - f[i] / blend) : 0.0;
    const double we = blend > 0 ? std::max(0.0, 1.0 - (1.0 - f[i]) / blend) : 0.0;
    d = ((1 - ws - we) * d + ws * start_dir + we * end_dir).normalized();
    out[i] = pts[i] + depth * d;
  }
  return out;
}

std::vector<Vec2> segment_points(const Vec2& a, const Vec2& b, const std::vector<double>& f) {
  std::vector<Vec2> p(f.size());
  for (std::size_t k = 0; k < f.size(); ++k) p[k] = a + f[k] * (b - a);
  p.front() = a;
  p.back() = b;
  return p;
}

std::vector<double> uniform_fractions(int cells) {
  std::vector<double> f(cells + 1);
  for (int k = 0; k <= cells; ++k) f[k] = static_cast<double>(k) / cells;
  return f;
}

Grid column_block(const std::vector<Vec2>& bottom, const std::vector<Vec2>& top,
                  const std::vector<std::vector<double>>& t) {
  Grid g(bottom.size());
  for (std::size_t i = 0; i < bottom.size(); ++i) {
    g[i].resize(t[i].size());
    for (std::size_t j = 0; j < t[i].size(); ++j) {
      if (j == 0) g[i][j] = bottom[i];
      else if (j + 1 == t[i].size()) g[i][j] = top[i];
      else g[i][j] = bottom[i] + t[i][j] * (top[i] - bottom[i]);
    }
  }
  return g;
}

std::vector<Vec2> points_at(const Path2D& path, const std::vector<double>& s, bool reversed) {
  std::vector<Vec2> out;
  out.reserve(s.size());
  const double L = path.length();
  for (std::size_t k = 0; k < s.size(); ++k) {
    // End points taken from the path ends, not from at(), so pieces meet exactly.
    if (k == 0) out.push_back(reversed ? path.back() : path.front());
    else if (k + 1 == s.size()) out.push_back(reversed ? path.front() : path.back());
    else out.push_back(path.at(reversed ? L - s[k] : s[k]));
  }
  return out;
}

std::vector<Vec2> points_uniform(const Path2D& path, int cells, bool reversed) {
  std::vector<double> s(cells + 1);
  for (int k = 0; k <= cells; ++k) s[k] = path.length() * k / cells;
  return points_at(path, s, reversed);
}

std::vector<Vec2> points_at_fractions(const Path2D& path, const std::vector<double>& f, bool reversed) {
  std::vector<double> s(f.size());
  for (std::size_t k = 0; k < f.size(); ++k) s[k] = f[k] * path.length();
  return points_at(path, s, reversed);
}

std::vector<Vec2> join(std::initializer_list<std::vector<Vec2>> pieces) {
  std::vector<Vec2> out;
  for (const auto& p : pieces) {
    out.insert(out.end(), out.empty() ? p.begin() : p.begin() + 1, p.end());
  }
  return out;
}

Path2D line_path(const Vec2& a, const Vec2& b) {
  Path2D p;
  p.add_line(a, b);
  return p;
}

}  // namespace rw::mesh
