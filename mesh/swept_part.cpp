#include "mesh/swept_part.hpp"

#include "mesh/hex_geometry.hpp"
#include "mesh/section_levels.hpp"
#include "mesh/transition_templates.hpp"

#include <algorithm>
#include <map>

namespace rw::mesh {
namespace {

class Sweeper {
 public:
  explicit Sweeper(const SweepInput& in)
      : in_(in), sec_(*in.section), lv_(*in.levels), level_(*in.node_level), n_(static_cast<int>(sec_.nodes.size())) {
    for (const auto& q : sec_.quads) {
      for (int k = 0; k < 4; ++k) {
        const auto key = std::minmax(q[k], q[(k + 1) % 4]);
        edge_id_.emplace(key, static_cast<int>(edge_id_.size()));
      }
    }
    for (const SweepLevel& l : lv_.level) {
      std::vector<int> idx(l.merged.size(), -1);
      int m = 0;
      for (std::size_t c = 0; c < l.merged.size(); ++c) if (l.merged[c]) idx[c] = m++;
      merged_index_.push_back(std::move(idx));
    }
    quad_tags_.resize(sec_.quads.size());
    for (const SectionMesh::TaggedEdge& te : sec_.edges) {
      const auto& q = sec_.quads[te.quad];
      quad_tags_[te.quad].push_back({q[te.local], q[(te.local + 1) % 4], te.tag});
    }
  }

  SweptPart run() {
    first_.resize(n_);
    for (int n = 0; n < n_; ++n) {
      const int l = level_[n];
      first_[n] = static_cast<Index>(out_.mesh.x.size());
      for (int t = 0; t < lv_.nodes(l); ++t) add_node(sec_.nodes[n], position(l, t), n);
    }
    for (std::size_t q = 0; q < sec_.quads.size(); ++q) sweep_quad(static_cast<int>(q));
    return std::move(out_);
  }

 private:
  struct Tag {
    int a, b;
    EdgeTag tag;
  };

  double position(int l, int t) const {
    const SweepLevel& L = lv_.level[l];
    const int c = L.cells();
    if (!lv_.periodic) return L.s[t];
    const int w = ((t % c) + c) % c;
    return L.s[w] + (L.s[c] - L.s[0]) * ((t - w) / c);
  }
  // Index in level l - 1 of node t of level l (periodic continuation).
  int fine_of(int l, int t) const {
    const SweepLevel& L = lv_.level[l];
    if (!lv_.periodic) return L.fine_index[t];
    const int c = L.cells(), cf = lv_.level[l - 1].cells();
    const int w = ((t % c) + c) % c;
    return L.fine_index[w] + cf * ((t - w) / c);
  }
  Index id(int n, int t) const {
    if (!lv_.periodic) return first_[n] + t;
    const int c = lv_.level[level_[n]].cells();
    return first_[n] + ((t % c) + c) % c;
  }
  Index add_node(const Vec2& p, double s, int origin) {
    const auto g = in_.place(p, s);
    out_.node_s.push_back(s);
    origin_.push_back(origin);
    return out_.mesh.add_node(g[0], g[1], g[2]);
  }
  // Inner nodes of the merged cells of level l at section point p: two per merged
  // cell, at the positions of the two inner fine nodes. Returns the first id.
  Index add_inner_nodes(int l, const Vec2& p, int origin) {
    const Index base = static_cast<Index>(out_.mesh.x.size());
    const SweepLevel& L = lv_.level[l];
    for (int c = 0; c < L.cells(); ++c) {
      if (!L.merged[c]) continue;
      const int f = fine_of(l, c);
      add_node(p, position(l - 1, f + 1), origin);
      add_node(p, position(l - 1, f + 2), origin);
    }
    return base;
  }
  // First inner node of rung (coarse node c, fine node f), at fraction(c, f) toward f.
  Index rung(int c, int f) {
    const auto key = std::make_pair(c, f);
    const auto it = rung_.find(key);
    if (it != rung_.end()) return it->second;
    const Vec2 p = sec_.nodes[c] + fraction(c, f) * (sec_.nodes[f] - sec_.nodes[c]);
    const Index base = add_inner_nodes(level_[c], p, n_ + edge_id_.at(std::minmax(c, f)));
    rung_.emplace(key, base);
    return base;
  }

  void emit(std::array<Index, 8> h, int quad, double s_lo, double s_hi) {
    if (in_.reversed) {
      for (int k = 0; k < 4; ++k) std::swap(h[k], h[k + 4]);
    }
    const auto [part, material] = in_.classify(quad, s_lo, s_hi);
    const Index e = out_.mesh.add_hex(h, part, material);
    for (int f = 0; f < 6; ++f) {
      std::array<Index, 4> nodes;
      for (int c = 0; c < 4; ++c) nodes[c] = h[kHexFaces[f][c]];
      record_face(e, nodes, quad);
    }
  }

  void record_face(Index e, const std::array<Index, 4>& nodes, int quad) {
    if (!lv_.periodic) {
      for (int end = 0; end < 2; ++end) {
        const double s_end = end == 0 ? lv_.level[0].s.front() : lv_.level[0].s.back();
        bool all = true;
        for (Index v : nodes) all &= out_.node_s[v] == s_end;
        if (all) out_.ends[end].push_back({e, nodes});
      }
    }
    for (const Tag& t : quad_tags_[quad]) {
      const int edge_origin = n_ + edge_id_.at(std::minmax(t.a, t.b));
      bool on = true;
      for (Index v : nodes) on &= origin_[v] == t.a || origin_[v] == t.b || origin_[v] == edge_origin;
      if (on) out_.tagged.push_back({t.tag, {e, nodes}});
    }
  }

  void sweep_quad(int q) {
    const auto& qd = sec_.quads[q];
    const QuadLevels ql = classify_quad(qd, level_);
    const int l = ql.level;
    const SweepLevel& L = lv_.level[l];
    // Node of section node n at the start (end = 0) or end (1) of coarse cell c.
    auto at = [&](int n, int c, int end) { return level_[n] == l ? id(n, c + end) : id(n, fine_of(l, c + end)); };
    for (int c = 0; c < L.cells(); ++c) {
      const double s_lo = position(l, c), s_hi = position(l, c + 1);
      if (ql.kind == QuadLevels::Kind::Regular || !L.merged[c]) {
        emit({at(qd[0], c, 0), at(qd[1], c, 0), at(qd[2], c, 0), at(qd[3], c, 0), at(qd[0], c, 1), at(qd[1], c, 1),
              at(qd[2], c, 1), at(qd[3], c, 1)},
             q, s_lo, s_hi);
        continue;
      }
      const int m = 2 * merged_index_[l][c];
      const int fi = fine_of(l, c);
      auto node = [&](const std::pair<int, int>& v) -> Index {
        const auto [pt, pos] = v;
        if (pt < 4) {
          const int n = qd[pt];
          if (level_[n] < l) return id(n, fi + pos);
          return id(n, pos == 0 ? c : c + 1);  // coarse corners exist at the ends only
        }
        const Index base = pt == kDiagonalPoint ? diagonal(q, ql) : rung(qd[pt - 4], qd[rung_fine_corner(ql, pt - 4)]);
        return base + m + (pos - 1);
      };
      for (const TemplateHex& th : template_hexes(ql)) {
        std::array<Index, 8> h;
        for (int v = 0; v < 8; ++v) h[v] = node(th[v]);
        emit(h, q, s_lo, s_hi);
      }
    }
  }

  // Fraction of rung (coarse c, fine f) from c to its inner nodes.
  double fraction(int c, int f) const {
    return rung_fraction_at(in_.place, sec_.nodes[c], sec_.nodes[f], lv_.merged_fine_size[level_[c]], in_.min_gap);
  }

  // First inner node of the diagonal of corner quad q (template_points).
  Index diagonal(int q, const QuadLevels& ql) {
    const auto it = corner_.find(q);
    if (it != corner_.end()) return it->second;
    const auto& qd = sec_.quads[q];
    std::array<Vec2, 4> corners;
    std::array<double, 4> f{};
    for (int i = 0; i < 4; ++i) corners[i] = sec_.nodes[qd[i]];
    for (int i : {(ql.k + 1) % 4, (ql.k + 3) % 4}) f[i] = fraction(qd[i], qd[ql.k]);
    const Vec2 p = template_points(corners, ql, f)[kDiagonalPoint];
    const Index base = add_inner_nodes(level_[qd[(ql.k + 2) % 4]], p, -1);
    corner_.emplace(q, base);
    return base;
  }

  const SweepInput& in_;
  const SectionMesh& sec_;
  const SweepLevels& lv_;
  const std::vector<int>& level_;
  const int n_;
  std::map<std::pair<int, int>, int> edge_id_;
  std::vector<std::vector<int>> merged_index_;
  std::vector<std::vector<Tag>> quad_tags_;
  std::vector<Index> first_;
  std::vector<int> origin_;  // section node, n + edge id (rung nodes), -1 (corner nodes)
  std::map<std::pair<int, int>, Index> rung_;
  std::map<int, Index> corner_;
  SweptPart out_;
};

}  // namespace

SweptPart sweep_section(const SweepInput& in) { return Sweeper(in).run(); }

}  // namespace rw::mesh
