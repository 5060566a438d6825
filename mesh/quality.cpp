#include "mesh/quality.hpp"

#include "mesh/hex_geometry.hpp"
#include "mesh/mesh_error.hpp"

#include <algorithm>
#include <sstream>

namespace rw::mesh {

void check_element_quality(TrackModelMesh& m) {
  MeshQuality& q = m.quality;
  q.min_scaled_jacobian = 2;
  q.max_aspect_ratio = 0;
  q.min_edge_m = 1e300;
  q.min_characteristic_length_m = 1e300;
  const std::size_t ne = m.element_count();
  for (std::size_t e = 0; e < ne; ++e) {
    HexPoints p;
    for (int c = 0; c < 8; ++c) {
      const Index n = m.hex[8 * e + c];
      p[c] = {m.x[n], m.y[n], m.z[n]};
    }
    for (int c = 0; c < 8; ++c) {
      if (!(corner_jacobian(p, c) > 0)) {
        double centre[3] = {0, 0, 0};
        for (const auto& v : p)
          for (int d = 0; d < 3; ++d) centre[d] += v[d] / 8;
        std::ostringstream os;
        os << "mesh quality: element " << e << " (part " << m.part_names[m.part[e]] << ") at (" << centre[0] << ", "
           << centre[1] << ", " << centre[2] << ") m has a non-positive Jacobian at corner " << c
           << " (" << corner_jacobian(p, c) << " m^3)";
        throw MeshError(os.str());
      }
      const double sj = corner_scaled_jacobian(p, c);
      if (sj < q.min_scaled_jacobian) {
        q.min_scaled_jacobian = sj;
        q.min_scaled_jacobian_element = static_cast<Index>(e);
      }
    }
    double lo, hi;
    edge_range(p, lo, hi);
    q.min_edge_m = std::min(q.min_edge_m, lo);
    if (hi / lo > q.max_aspect_ratio) {
      q.max_aspect_ratio = hi / lo;
      q.max_aspect_ratio_element = static_cast<Index>(e);
    }
    const double lc = characteristic_length(p);
    if (lc < q.min_characteristic_length_m) {
      q.min_characteristic_length_m = lc;
      q.min_characteristic_length_element = static_cast<Index>(e);
    }
  }
}

}  // namespace rw::mesh
