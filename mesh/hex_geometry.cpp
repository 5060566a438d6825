#include "mesh/hex_geometry.hpp"

#include <algorithm>
#include <cmath>

// Plain arithmetic (no Eigen expressions): these run over every element after
// meshing, also in unoptimised sanitizer builds.
namespace rw::mesh {
namespace {
constexpr int kCornerNeighbours[8][3] = {{1, 3, 4}, {2, 0, 5}, {3, 1, 6}, {0, 2, 7},
                                         {7, 5, 0}, {4, 6, 1}, {5, 7, 2}, {6, 4, 3}};
constexpr double kRef[8][3] = {{-1, -1, -1}, {1, -1, -1}, {1, 1, -1}, {-1, 1, -1},
                               {-1, -1, 1},  {1, -1, 1},  {1, 1, 1},  {-1, 1, 1}};

double det3(const double a[3], const double b[3], const double c[3]) {
  return a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0]) + a[2] * (b[0] * c[1] - b[1] * c[0]);
}

void edges(const HexPoints& p, int c, double e[3][3]) {
  for (int k = 0; k < 3; ++k)
    for (int d = 0; d < 3; ++d) e[k][d] = p[kCornerNeighbours[c][k]][d] - p[c][d];
}

double length(const double v[3]) { return std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]); }
}  // namespace

double corner_jacobian(const HexPoints& p, int c) {
  double e[3][3];
  edges(p, c, e);
  // det[e1 e2 e3] = (e1 x e2) . e3
  return det3(e[0], e[1], e[2]);
}

double corner_scaled_jacobian(const HexPoints& p, int c) {
  double e[3][3];
  edges(p, c, e);
  const double l = length(e[0]) * length(e[1]) * length(e[2]);
  return l > 0 ? det3(e[0], e[1], e[2]) / l : -1.0;
}

double hex_volume(const HexPoints& p) {
  const double g = 1.0 / std::sqrt(3.0);
  double v = 0;
  for (int q = 0; q < 8; ++q) {
    const double xi = kRef[q][0] * g, eta = kRef[q][1] * g, zeta = kRef[q][2] * g;
    double J[3][3] = {{0, 0, 0}, {0, 0, 0}, {0, 0, 0}};  // J[d][r] = d x_d / d xi_r
    for (int n = 0; n < 8; ++n) {
      const double a = kRef[n][0], b = kRef[n][1], c = kRef[n][2];
      const double dn[3] = {a * (1 + b * eta) * (1 + c * zeta) / 8, b * (1 + a * xi) * (1 + c * zeta) / 8,
                            c * (1 + a * xi) * (1 + b * eta) / 8};
      for (int d = 0; d < 3; ++d)
        for (int r = 0; r < 3; ++r) J[d][r] += p[n][d] * dn[r];
    }
    v += det3(J[0], J[1], J[2]);
  }
  return v;
}

double face_area(const HexPoints& p, int f) {
  double d1[3], d2[3];
  for (int d = 0; d < 3; ++d) {
    d1[d] = p[kHexFaces[f][2]][d] - p[kHexFaces[f][0]][d];
    d2[d] = p[kHexFaces[f][3]][d] - p[kHexFaces[f][1]][d];
  }
  const double c[3] = {d1[1] * d2[2] - d1[2] * d2[1], d1[2] * d2[0] - d1[0] * d2[2], d1[0] * d2[1] - d1[1] * d2[0]};
  return 0.5 * length(c);
}

void edge_range(const HexPoints& p, double& min_edge, double& max_edge) {
  min_edge = 1e300;
  max_edge = 0;
  for (const auto& e : kHexEdges) {
    const double d[3] = {p[e[1]][0] - p[e[0]][0], p[e[1]][1] - p[e[0]][1], p[e[1]][2] - p[e[0]][2]};
    const double l = length(d);
    min_edge = std::min(min_edge, l);
    max_edge = std::max(max_edge, l);
  }
}

double characteristic_length(const HexPoints& p) {
  double amax = 0;
  for (int f = 0; f < 6; ++f) amax = std::max(amax, face_area(p, f));
  return hex_volume(p) / amax;
}

double min_scaled_jacobian(const HexPoints& p) {
  double m = 2;
  for (int c = 0; c < 8; ++c) m = std::min(m, corner_scaled_jacobian(p, c));
  return m;
}

}  // namespace rw::mesh
