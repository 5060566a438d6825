#include "mesh/slab_part.hpp"

#include "mesh/grading.hpp"

#include <algorithm>
#include <cmath>

namespace rw::mesh {
namespace {
std::size_t nearest(const std::vector<double>& v, double x) {
  const auto it = std::lower_bound(v.begin(), v.end(), x);
  if (it == v.begin()) return 0;
  if (it == v.end()) return v.size() - 1;
  const std::size_t k = static_cast<std::size_t>(it - v.begin());
  return (x - v[k - 1] <= v[k] - x) ? k - 1 : k;
}
}  // namespace

Index SlabPart::nearest_top_node(double x, double y) const {
  return node(nearest(xs, x), nearest(ys, y), zs.size() - 1);
}

SlabPart build_slab_part(const TrackModelParams& p, double foot_width) {
  const MeshControls& m = p.mesh;
  SlabPart s;
  const double x0 = p.rail.centre_x_m - p.rail.length_m / 2, x1 = p.rail.centre_x_m + p.rail.length_m / 2;
  const int nx = std::max(1, static_cast<int>(std::ceil(p.rail.length_m / m.slab_size_m - 1e-9)));
  for (int i = 0; i <= nx; ++i) s.xs.push_back(i == nx ? x1 : x0 + p.rail.length_m * i / nx);
  SizeField fy;
  const double hf = std::min(m.slab_size_m, foot_width / 6);
  fy.zones = {{-foot_width / 2, foot_width / 2, hf}};
  fy.max_size = m.slab_size_m;
  fy.ratio = m.grading_ratio;
  const double y_in = p.slab.track_centre_offset_m, y_out = y_in - p.slab.width_m;
  s.ys = graded_nodes(y_out, y_in, fy, {});
  const double z_top = -p.fasteners.pad_height_m, z_bot = z_top - p.slab.thickness_m;
  const int nz = std::max(2, static_cast<int>(std::ceil(p.slab.thickness_m / m.slab_size_m - 1e-9)));
  for (int k = 0; k <= nz; ++k) s.zs.push_back(k == nz ? z_top : z_bot + p.slab.thickness_m * k / nz);

  PartMesh& pm = s.mesh;
  for (std::size_t j = 0; j < s.ys.size(); ++j)
    for (std::size_t k = 0; k < s.zs.size(); ++k)
      for (std::size_t i = 0; i < s.xs.size(); ++i) pm.add_node(s.xs[i], s.ys[j], s.zs[k]);
  const std::size_t ni = s.xs.size() - 1, nj = s.ys.size() - 1, nk = s.zs.size() - 1;
  for (std::size_t j = 0; j < nj; ++j) {
    for (std::size_t k = 0; k < nk; ++k) {
      for (std::size_t i = 0; i < ni; ++i) {
        const std::array<Index, 8> n{s.node(i, j, k),         s.node(i + 1, j, k),     s.node(i + 1, j + 1, k),
                                     s.node(i, j + 1, k),     s.node(i, j, k + 1),     s.node(i + 1, j, k + 1),
                                     s.node(i + 1, j + 1, k + 1), s.node(i, j + 1, k + 1)};
        const Index e = pm.add_hex(n, kPartSlab, kSlabConcrete);
        if (k == 0) pm.faces["slab_bottom"].push_back({e, {n[0], n[1], n[2], n[3]}});
        if (k + 1 == nk) pm.faces["slab_top"].push_back({e, {n[4], n[5], n[6], n[7]}});
        if (i == 0) pm.faces["slab_end_min_x"].push_back({e, {n[0], n[3], n[7], n[4]}});
        if (i + 1 == ni) pm.faces["slab_end_max_x"].push_back({e, {n[1], n[2], n[6], n[5]}});
      }
    }
  }
  return s;
}

}  // namespace rw::mesh
