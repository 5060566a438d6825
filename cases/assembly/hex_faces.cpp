#include "cases/assembly/hex_faces.hpp"

#include "kernels/hex_geometry.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <stdexcept>
#include <string>

namespace rw {

std::vector<HexFace> hex_faces_of_surface(const mesh::TrackModelMesh& m, const mesh::Surface& s) {
  std::vector<HexFace> faces;
  faces.reserve(s.quads.size());
  for (std::size_t q = 0; q < s.quads.size(); ++q) {
    const mesh::Index e = s.quad_element[q];
    std::array<mesh::Index, 4> want = s.quads[q];
    std::sort(want.begin(), want.end());
    HexFace f;
    for (std::size_t b = 0; b < m.blocks.size(); ++b)
      if (e >= m.blocks[b].begin && e < m.blocks[b].end) f.block = static_cast<std::int32_t>(b), f.element = e - m.blocks[b].begin;
    for (int k = 0; k < 6 && f.block >= 0; ++k) {
      std::array<mesh::Index, 4> have;
      for (int c = 0; c < 4; ++c) have[c] = m.hex[8 * static_cast<std::size_t>(e) + hex::kFaces[k][c]];
      std::sort(have.begin(), have.end());
      if (have == want) f.face = k;
    }
    if (f.face < 0)
      throw std::invalid_argument("surface quad " + std::to_string(q) + " is not a face of its element " +
                                  std::to_string(e));
    faces.push_back(f);
  }
  return faces;
}

std::vector<std::pair<std::int32_t, double>> node_tributary_areas(const mesh::TrackModelMesh& m, const mesh::Surface& s) {
  std::map<std::int32_t, double> area;
  for (const auto& q : s.quads) {
    // Quad area from its diagonals: |d1 x d2| / 2.
    const auto p = [&](int c, const std::vector<double>& v) { return v[static_cast<std::size_t>(q[c])]; };
    const double d1[3] = {p(2, m.x) - p(0, m.x), p(2, m.y) - p(0, m.y), p(2, m.z) - p(0, m.z)};
    const double d2[3] = {p(3, m.x) - p(1, m.x), p(3, m.y) - p(1, m.y), p(3, m.z) - p(1, m.z)};
    const double a = 0.5 * std::hypot(d1[1] * d2[2] - d1[2] * d2[1], d1[2] * d2[0] - d1[0] * d2[2],
                                      d1[0] * d2[1] - d1[1] * d2[0]);
    for (int c = 0; c < 4; ++c) area[q[c]] += a / 4;
  }
  return {area.begin(), area.end()};
}

}  // namespace rw
