#include "cases/run/probes/running_surface_depth.hpp"

#include "cases/run/probes/element_stress.hpp"

#include <cmath>
#include <limits>
#include <set>

namespace rw {

namespace {

std::set<mesh::Index> surface_nodes(const TrackModel& m, const char* name) {
  std::set<mesh::Index> nodes;
  for (const auto& q : m.mesh.surfaces.at(name).quads) nodes.insert(q.begin(), q.end());
  return nodes;
}

}  // namespace

double running_surface_depth_m(const TrackModel& m, std::int32_t element) {
  const mesh::TrackModelMesh& g = m.mesh;
  const std::array<double, 3> c = element_reference_centroid(m, element);
  double best = std::numeric_limits<double>::infinity(), depth = 0.0;
  if (g.part[static_cast<std::size_t>(element)] == mesh::kPartWheel) {
    const std::array<double, 3>& o = g.wheel.centre;
    const double rc = std::hypot(c[0] - o[0], c[2] - o[2]), ac = std::atan2(c[2] - o[2], c[0] - o[0]);
    for (mesh::Index n : surface_nodes(m, "wheel_tread")) {
      const double r = std::hypot(g.x[n] - o[0], g.z[n] - o[2]);
      const double a = std::remainder(std::atan2(g.z[n] - o[2], g.x[n] - o[0]) - ac, 2 * M_PI);
      const double dist = std::hypot(g.y[n] - c[1], r * a);
      if (dist < best) best = dist, depth = r - rc;
    }
    return depth;
  }
  for (mesh::Index n : surface_nodes(m, "rail_top")) {
    const double dist = std::hypot(g.x[n] - c[0], g.y[n] - c[1]);
    if (dist < best) best = dist, depth = g.z[n] - c[2];
  }
  return depth;
}

}  // namespace rw
