#include "mesh/section_levels.hpp"

#include "mesh/mesh_error.hpp"

#include <algorithm>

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
      } else if (p.mask != 0) {
        // Rungs: edges joining a fine and a coarse node.
        double shortest = 1e300;
        for (int k = 0; k < 4; ++k) {
          const int a = q[k], b = q[(k + 1) % 4];
          if ((lv[a] < p.level) != (lv[b] < p.level)) shortest = std::min(shortest, (s.nodes[a] - s.nodes[b]).norm());
        }
        const double thin = __builtin_popcount(static_cast<unsigned>(p.mask)) == 1 ? kCornerThinness : kEdgeThinness;
        const double need = std::max(kMinRungRatio * rules.sweep_size(p.level - 1, static_cast<int>(qi)), rules.min_length / thin);
        if (shortest < need) {
          for (int n : q) if (lv[n] > p.level - 1) move(n, p.level - 1);
        }
      }
    }
  }
  return lv;
}

}  // namespace rw::mesh
