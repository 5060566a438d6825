#include "cases/run/probes/element_stress.hpp"

#include <cmath>

namespace rw {

double von_mises(double sxx, double syy, double szz, double sxy, double syz, double szx) {
  const double a = sxx - syy, b = syy - szz, c = szz - sxx;
  return std::sqrt(0.5 * (a * a + b * b + c * c) + 3.0 * (sxy * sxy + syz * syz + szx * szx));
}

void element_von_mises(const TrackModel& m, std::span<double> vm) {
  const Domain& d = *m.domain;
  for (std::size_t b = 0; b < d.blocks.size(); ++b) {
    const HexBlock& k = d.blocks[b];
    const std::size_t first = static_cast<std::size_t>(m.mesh.blocks[b].begin);
    for (std::size_t e = 0; e < k.count; ++e)
      vm[first + e] = von_mises(k.sxx[e], k.syy[e], k.szz[e], k.sxy[e], k.syz[e], k.szx[e]);
  }
}

const std::string& element_body(const TrackModel& m, std::int32_t element) {
  return m.mesh.part_names.at(static_cast<std::size_t>(m.mesh.part[static_cast<std::size_t>(element)]));
}

bool is_steel_body(const TrackModel& m, std::int32_t element) {
  return m.mesh.part[static_cast<std::size_t>(element)] != mesh::kPartSlab;
}

std::array<double, 3> element_centroid(const TrackModel& m, std::int32_t element) {
  const NodeState& n = m.domain->nodes;
  std::array<double, 3> c{};
  for (int k = 0; k < 8; ++k) {
    const std::size_t i = static_cast<std::size_t>(m.mesh.hex[8 * static_cast<std::size_t>(element) + k]);
    c[0] += n.x[i] / 8, c[1] += n.y[i] / 8, c[2] += n.z[i] / 8;
  }
  return c;
}

std::array<double, 3> element_reference_centroid(const TrackModel& m, std::int32_t element) {
  std::array<double, 3> c{};
  for (int k = 0; k < 8; ++k) {
    const std::size_t i = static_cast<std::size_t>(m.mesh.hex[8 * static_cast<std::size_t>(element) + k]);
    c[0] += m.mesh.x[i] / 8, c[1] += m.mesh.y[i] / 8, c[2] += m.mesh.z[i] / 8;
  }
  return c;
}

}  // namespace rw
