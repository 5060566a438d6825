#include "mesh/fasteners.hpp"

#include "mesh/mesh_error.hpp"

#include <algorithm>
#include <cmath>
#include <map>

namespace rw::mesh {

std::vector<Fastener> build_fasteners(const TrackModelParams& p, const RailPart& rail, const SlabPart& slab) {
  const FastenerParams& f = p.fasteners;
  const PartMesh& pm = rail.mesh;
  const double x0 = rail.levels.level[0].s.front(), x1 = rail.levels.level[0].s.back(), half = f.pad_length_m / 2;
  // Foot-bottom faces: two node pairs at two x positions (the foot carries one sweep level).
  struct FootFace {
    double xa, xb, width;
    Index a0, a1, b0, b1;  // nodes at xa, at xb
  };
  std::vector<FootFace> faces;
  for (const NamedFace& nf : pm.faces.at("rail_foot_bottom")) {
    std::array<Index, 4> n = nf.nodes;
    std::sort(n.begin(), n.end(), [&](Index u, Index v) { return pm.x[u] < pm.x[v]; });
    if (pm.x[n[0]] != pm.x[n[1]] || pm.x[n[2]] != pm.x[n[3]] || !(pm.x[n[1]] < pm.x[n[2]])) {
      throw MeshError("internal: a rail foot-bottom face is not swept along x");
    }
    const double width = std::hypot(pm.y[n[1]] - pm.y[n[0]], pm.z[n[1]] - pm.z[n[0]]);
    faces.push_back({pm.x[n[0]], pm.x[n[2]], width, n[0], n[1], n[2], n[3]});
  }
  std::vector<Fastener> out;
  const long k0 = static_cast<long>(std::ceil((x0 + half + f.weld_offset_m) / f.spacing_m - 1e-9));
  const long k1 = static_cast<long>(std::floor((x1 - half + f.weld_offset_m) / f.spacing_m + 1e-9));
  for (long k = k0; k <= k1; ++k) {
    const double xc = -f.weld_offset_m + k * f.spacing_m, lo = xc - half, hi = xc + half;
    std::map<Index, double> weight;  // rail node -> tributary area
    for (const FootFace& ff : faces) {
      const double ca = std::max(lo, ff.xa), cb = std::min(hi, ff.xb);
      if (cb <= ca) continue;
      // Integrals of the linear shape functions (1 - s) and s over the clipped range.
      const double len = ff.xb - ff.xa, sa = (ca - ff.xa) / len, sb = (cb - ff.xa) / len;
      const double w_left = len * ((sb - sa) - 0.5 * (sb * sb - sa * sa)), w_right = len * 0.5 * (sb * sb - sa * sa);
      weight[ff.a0] += 0.5 * ff.width * w_left;
      weight[ff.a1] += 0.5 * ff.width * w_left;
      weight[ff.b0] += 0.5 * ff.width * w_right;
      weight[ff.b1] += 0.5 * ff.width * w_right;
    }
    double total = 0;
    for (const auto& [n, w] : weight) total += w;
    if (!(total > 0)) throw MeshError("internal: fastener at x = " + std::to_string(xc) + " m has no pad area");
    Fastener fs{xc, {}};
    for (const auto& [n, w] : weight) {
      if (w <= 0) continue;
      fs.springs.push_back({n, slab.nearest_top_node(pm.x[n], pm.y[n]), w / total});
    }
    out.push_back(std::move(fs));
  }
  if (out.empty()) throw MeshError("fasteners: no fastener pad fits on the rail (check fasteners.spacing_m and rail.length_m)");
  return out;
}

}  // namespace rw::mesh
