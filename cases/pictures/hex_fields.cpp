#include "cases/pictures/hex_fields.hpp"

#include "mesh/hex_geometry.hpp"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace rw::pictures {

std::vector<std::uint8_t> select_cells(std::span<const double> cell_part, std::span<const int> parts) {
  std::vector<std::uint8_t> s(cell_part.size(), 0);
  for (std::size_t e = 0; e < cell_part.size(); ++e)
    s[e] = std::find(parts.begin(), parts.end(), static_cast<int>(cell_part[e])) != parts.end();
  return s;
}

std::vector<double> cell_volumes(std::span<const double> x, std::span<const double> y, std::span<const double> z,
                                 std::span<const std::int32_t> hex) {
  std::vector<double> v(hex.size() / 8);
  for (std::size_t e = 0; e < v.size(); ++e) {
    mesh::HexPoints p;
    for (int c = 0; c < 8; ++c) {
      const auto n = static_cast<std::size_t>(hex[8 * e + c]);
      p[c] = {x[n], y[n], z[n]};
    }
    v[e] = mesh::hex_volume(p);
  }
  return v;
}

std::vector<double> nodal_average(std::span<const std::int32_t> hex, std::size_t node_count,
                                  std::span<const double> cell_values, std::span<const double> volumes,
                                  std::span<const std::uint8_t> selected) {
  const std::size_t cells = hex.size() / 8;
  if (cell_values.size() != cells || volumes.size() != cells || selected.size() != cells)
    throw std::invalid_argument("nodal_average: " + std::to_string(cells) + " cells but " +
                                std::to_string(cell_values.size()) + " values, " + std::to_string(volumes.size()) +
                                " volumes, " + std::to_string(selected.size()) + " selection flags");
  std::vector<double> sum(node_count, 0.0), weight(node_count, 0.0);
  for (std::size_t e = 0; e < cells; ++e) {
    if (!selected[e]) continue;
    // |V|: an inverted element (it would stop the run) still weighs positively.
    const double w = std::fabs(volumes[e]);
    for (int c = 0; c < 8; ++c) {
      const auto n = static_cast<std::size_t>(hex[8 * e + c]);
      sum[n] += w * cell_values[e];
      weight[n] += w;
    }
  }
  for (std::size_t n = 0; n < node_count; ++n) sum[n] = weight[n] > 0 ? sum[n] / weight[n] : 0.0;
  return sum;
}

std::vector<double> vector_magnitude(std::span<const double> v) {
  std::vector<double> m(v.size() / 3);
  for (std::size_t i = 0; i < m.size(); ++i) m[i] = std::sqrt(v[3 * i] * v[3 * i] + v[3 * i + 1] * v[3 * i + 1] + v[3 * i + 2] * v[3 * i + 2]);
  return m;
}

DisplacementSplit split_displacement(std::span<const double> x, std::span<const double> y, std::span<const double> z,
                                     std::span<const double> u, std::span<const std::uint8_t> rigid_nodes,
                                     double scale) {
  const std::size_t n = x.size();
  if (u.size() != 3 * n || rigid_nodes.size() != n)
    throw std::invalid_argument("split_displacement: " + std::to_string(n) + " nodes but " + std::to_string(u.size()) +
                                " displacement values and " + std::to_string(rigid_nodes.size()) + " flags");
  DisplacementSplit out;
  out.deformation.assign(u.begin(), u.end());
  out.drawn.resize(3 * n);
  for (std::size_t i = 0; i < 3 * n; ++i) out.drawn[i] = scale * u[i];

  // Centroids of the reference and current positions of the rigid set.
  Eigen::Vector3d c0 = Eigen::Vector3d::Zero(), c1 = Eigen::Vector3d::Zero();
  std::size_t count = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (!rigid_nodes[i]) continue;
    const Eigen::Vector3d p(x[i], y[i], z[i]);
    c0 += p;
    c1 += p + Eigen::Vector3d(u[3 * i], u[3 * i + 1], u[3 * i + 2]);
    ++count;
  }
  if (count < 3) return out;
  c0 /= static_cast<double>(count);
  c1 /= static_cast<double>(count);
  Eigen::Matrix3d h = Eigen::Matrix3d::Zero();
  for (std::size_t i = 0; i < n; ++i) {
    if (!rigid_nodes[i]) continue;
    const Eigen::Vector3d p = Eigen::Vector3d(x[i], y[i], z[i]) - c0;
    const Eigen::Vector3d q = Eigen::Vector3d(x[i] + u[3 * i], y[i] + u[3 * i + 1], z[i] + u[3 * i + 2]) - c1;
    h += p * q.transpose();
  }
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(h, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d d = Eigen::Matrix3d::Identity();
  d(2, 2) = (svd.matrixV() * svd.matrixU().transpose()).determinant() < 0 ? -1.0 : 1.0;  // a rotation, not a reflection
  const Eigen::Matrix3d r = svd.matrixV() * d * svd.matrixU().transpose();
  for (std::size_t i = 0; i < n; ++i) {
    if (!rigid_nodes[i]) continue;
    const Eigen::Vector3d p(x[i], y[i], z[i]);
    const Eigen::Vector3d rigid = r * (p - c0) + c1 - p;  // displacement of the rigid motion
    for (int k = 0; k < 3; ++k) {
      const double def = u[3 * i + k] - rigid[k];
      out.deformation[3 * i + k] = def;
      out.drawn[3 * i + k] = rigid[k] + scale * def;
    }
  }
  return out;
}

std::vector<std::uint8_t> nodes_of_cells(std::span<const std::int32_t> hex, std::size_t node_count,
                                         std::span<const std::uint8_t> selected) {
  std::vector<std::uint8_t> used(node_count, 0);
  for (std::size_t e = 0; e < selected.size(); ++e)
    if (selected[e])
      for (int c = 0; c < 8; ++c) used[static_cast<std::size_t>(hex[8 * e + c])] = 1;
  return used;
}

}  // namespace rw::pictures
