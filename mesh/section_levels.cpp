#include "mesh/section_levels.hpp"

#include "mesh/hex_geometry.hpp"
#include "mesh/mesh_error.hpp"
#include "mesh/transition_templates.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <tuple>

namespace rw::mesh {
namespace {

// Fine-node bit mask of a quad relative to its coarsest level L, and whether any
// node lies more than one level below L.
struct Pattern {
  int level, mask;
  bool jump;
};
Pattern pattern(const std::array<int, 4>& q, const std::vector<int>& lv) {
  Pattern p{0, 0, false};
  for (int n : q) p.level = std::max(p.level, lv[n]);
  for (int k = 0; k < 4; ++k) {
    if (lv[q[k]] < p.level) p.mask |= 1 << k;
    if (lv[q[k]] < p.level - 1) p.jump = true;
  }
  return p;
}

bool valid_mask(int mask) {
  // None, one corner, or two adjacent corners (edges 01, 12, 23, 30).
  const int bits = __builtin_popcount(static_cast<unsigned>(mask));
  return bits == 0 || bits == 1 || (bits == 2 && mask != 0b0101 && mask != 0b1010);
}

// The merged cells of each level that differ in shape: their four fine positions
// (distinct triples of fine cell sizes; the sweeps are translation or rotation
// invariant apart from the weld's small offset).
std::vector<std::vector<std::array<double, 4>>> distinct_merged_cells(const SweepLevels& lv) {
  std::vector<std::vector<std::array<double, 4>>> out(lv.count());
  for (int l = 1; l < lv.count(); ++l) {
    const SweepLevel& L = lv.level[l];
    const SweepLevel& F = lv.level[l - 1];
    const int cf = F.cells();
    const double period = F.s.back() - F.s.front();
    auto pos = [&](int t) { return t <= cf ? F.s[t] : F.s[t - cf] + period; };
    std::map<std::array<long long, 3>, std::array<double, 4>> seen;
    for (int c = 0; c < L.cells(); ++c) {
      if (!L.merged[c]) continue;
      const int f = L.fine_index[c];
      const std::array<double, 4> sp{pos(f), pos(f + 1), pos(f + 2), pos(f + 3)};
      std::array<long long, 3> key;
      for (int k = 0; k < 3; ++k) key[k] = std::llround((sp[k + 1] - sp[k]) * 1e9);
      seen.emplace(key, sp);
    }
    for (const auto& kv : seen) out[l].push_back(kv.second);
  }
  return out;
}

// Measures the template elements a transition quad would get (transition_templates.hpp)
// against those of its plain fine hexahedra; results cached per quad and pattern.
class TemplateShapes {
 public:
  TemplateShapes(const SectionMesh& s, const LevelRules& r)
      : s_(s), r_(r), cells_(distinct_merged_cells(*r.levels)) {}

  // True when moving the transition off quad q (giving it the finer level) is wanted.
  bool refine(int q, const std::vector<int>& lv) const {
    const auto& quad = s_.quads[q];
    const QuadLevels ql = classify_quad(quad, lv);
    const auto key = std::make_tuple(q, static_cast<int>(ql.kind), ql.level, ql.k);
    const auto it = cache_.find(key);
    if (it != cache_.end()) return it->second;
    const bool r = measure(q, ql);
    cache_.emplace(key, r);
    return r;
  }

 private:
  HexPoints hex(const std::array<std::pair<Vec2, double>, 8>& v) const {
    HexPoints h;
    for (int k = 0; k < 8; ++k) h[k] = r_.place(v[k].first, v[k].second);
    if (r_.reversed) {
      for (int k = 0; k < 4; ++k) std::swap(h[k], h[k + 4]);
    }
    return h;
  }

  bool measure(int q, const QuadLevels& ql) const {
    const auto& quad = s_.quads[q];
    const int l = ql.level;
    std::array<Vec2, 4> c;
    for (int i = 0; i < 4; ++i) c[i] = s_.nodes[quad[i]];
    std::array<double, 4> f{};
    const std::vector<TemplateHex> hexes = template_hexes(ql);
    double shortest_rung = 1e300, h = 0;  // h: the finer level's sweep cell at the rungs [m]
    for (const TemplateHex& th : hexes) {
      for (const auto& [pt, pos] : th) {
        if (pt < 4 || pt == kDiagonalPoint) continue;
        const int i = pt - 4;
        const Vec2& fine = c[rung_fine_corner(ql, i)];
        const double ds = r_.levels->merged_fine_size[l];
        f[i] = rung_fraction_at(r_.place, c[i], fine, ds, r_.min_length);
        shortest_rung = std::min(shortest_rung, (fine - c[i]).norm());
        h = std::max(h, sweep_length(r_.place, 0.5 * (c[i] + fine), ds));
      }
    }
    const std::array<Vec2, 9> pts = template_points(c, ql, f);
    double t_sj = 2, t_lc = 1e300, p_sj = 2, p_lc = 1e300;
    for (const std::array<double, 4>& sp : cells_[l]) {
      for (const TemplateHex& th : hexes) {
        std::array<std::pair<Vec2, double>, 8> v;
        for (int k = 0; k < 8; ++k) v[k] = {pts[th[k].first], sp[th[k].second]};
        const HexPoints hx = hex(v);
        t_sj = std::min(t_sj, min_scaled_jacobian(hx));
        t_lc = std::min(t_lc, characteristic_length(hx));
      }
      for (int j = 0; j < 3; ++j) {
        const HexPoints hx = hex({{{c[0], sp[j]}, {c[1], sp[j]}, {c[2], sp[j]}, {c[3], sp[j]}, {c[0], sp[j + 1]},
                                  {c[1], sp[j + 1]}, {c[2], sp[j + 1]}, {c[3], sp[j + 1]}}});
        p_sj = std::min(p_sj, min_scaled_jacobian(hx));
        p_lc = std::min(p_lc, characteristic_length(hx));
      }
    }
    if (t_lc < std::min(r_.min_length, 0.5 * p_lc)) return true;
    // A poor scaled Jacobian: refining moves the transition to quads that are larger
    // relative to the finer sweep cells, which helps when a rung is shorter than those
    // cells, not when the cells are short (the circumference near the axle: refining
    // there spread the finest level to the bore).
    return t_sj < std::min(kMinTemplateJacobian, p_sj) && shortest_rung < h;
  }

  const SectionMesh& s_;
  const LevelRules& r_;
  const std::vector<std::vector<std::array<double, 4>>> cells_;
  mutable std::map<std::tuple<int, int, int, int>, bool> cache_;
};

}  // namespace

SurfaceLayer surface_layer_for(const MeshControls& m) {
  // The rungs of the transition row join level-0 nodes (path size) to level-1 nodes:
  // the rule of section_node_levels for that row.
  const double min_last = std::max(kMinRungRatio * m.path_size_m,
                                   kTemplateLengthFraction * m.contact_size_m / kEdgeThinness);
  return surface_layer(m.contact_size_m, m.fine_depth_m, m.grading_ratio, m.path_depth_m, min_last);
}

QuadLevels classify_quad(const std::array<int, 4>& q, const std::vector<int>& lv) {
  const Pattern p = pattern(q, lv);
  if (p.jump || !valid_mask(p.mask)) throw MeshError("internal: invalid sweep-level pattern on a section quad");
  if (p.mask == 0) return {QuadLevels::Kind::Regular, p.level, 0};
  for (int k = 0; k < 4; ++k) {
    if (p.mask == (1 << k)) return {QuadLevels::Kind::Corner, p.level, k};
    // Fine corners k+2, k+3: the coarse edge is k, k+1.
    if (p.mask == ((1 << ((k + 2) % 4)) | (1 << ((k + 3) % 4)))) return {QuadLevels::Kind::Edge, p.level, k};
  }
  throw MeshError("internal: unreachable quad pattern");
}

std::vector<int> section_node_levels(const SectionMesh& s, const LevelRules& rules) {
  const TemplateShapes shapes(s, rules);
  const std::vector<int>& quad_level = rules.quad_level;
  const std::vector<char>& exact = rules.exact;
  std::vector<int> lv(s.nodes.size(), 1 << 20);
  std::vector<char> fixed(s.nodes.size(), 0);
  for (std::size_t q = 0; q < s.quads.size(); ++q) {
    for (int n : s.quads[q]) {
      lv[n] = std::min(lv[n], quad_level[q]);
      if (exact[q]) fixed[n] = 1;
    }
  }
  bool changed = true;
  auto move = [&](int n, int to) {
    if (lv[n] != to) {
      lv[n] = to;
      changed = true;
    }
  };
  // Coarsen free nodes: a fine node of an invalid quad takes the quad's coarse level.
  while (changed) {
    changed = false;
    for (const auto& q : s.quads) {
      const Pattern p = pattern(q, lv);
      if (!p.jump && valid_mask(p.mask)) continue;
      bool free = true;
      for (int n : q) if (lv[n] < p.level) free &= !fixed[n];
      if (!free) continue;
      for (int n : q) if (lv[n] < p.level) move(n, p.level);
    }
  }
  // Refine what is left (and the same-level groups).
  changed = true;
  while (changed) {
    changed = false;
    for (const auto& group : rules.same_level) {
      int m = 1 << 20;
      for (int n : group) m = std::min(m, lv[n]);
      for (int n : group) if (lv[n] > m) move(n, m);
    }
    for (std::size_t qi = 0; qi < s.quads.size(); ++qi) {
      const auto& q = s.quads[qi];
      const Pattern p = pattern(q, lv);
      int lo = p.level;
      for (int n : q) lo = std::min(lo, lv[n]);
      if (p.jump) {
        for (int n : q) if (lv[n] > lo + 1) move(n, lo + 1);
      } else if (!valid_mask(p.mask)) {
        for (int n : q) if (lv[n] > p.level - 1) move(n, p.level - 1);
      } else if (p.mask != 0 && shapes.refine(static_cast<int>(qi), lv)) {
        for (int n : q) if (lv[n] > p.level - 1) move(n, p.level - 1);
      }
    }
  }
  return lv;
}

}  // namespace rw::mesh
