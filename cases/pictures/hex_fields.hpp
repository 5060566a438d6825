// Field preparation on a hex mesh for drawing: which cells are drawn (by part
// id), cell values averaged onto the nodes, and the displacement to draw
// for a deformation scale factor. Pure functions on borrowed arrays (node
// coordinates [n], connectivity [8e] VTK order, cell arrays [e], point
// vectors [3n] tuple-major); results are owned.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

namespace rw::pictures {

// 1 for every cell whose part id (cell array "part", as double) is in `parts`.
std::vector<std::uint8_t> select_cells(std::span<const double> cell_part, std::span<const int> parts);

// Exact volume of every cell (2x2x2 Gauss rule on the trilinear hexahedron) [m^3].
std::vector<double> cell_volumes(std::span<const double> x, std::span<const double> y, std::span<const double> z,
                                 std::span<const std::int32_t> hex);

// Volume-weighted nodal average of a cell field over the selected cells: node
// value = sum(V_e f_e) / sum(V_e) over the selected cells that use the node
// (the usual "nodal averaging" of FE post-processors: continuous contours,
// peaks slightly lowered at coarse resolution). Nodes of no selected cell get
// 0. Summed in element order: deterministic.
std::vector<double> nodal_average(std::span<const std::int32_t> hex, std::size_t node_count,
                                  std::span<const double> cell_values, std::span<const double> volumes,
                                  std::span<const std::uint8_t> selected);

// Magnitude of each tuple of a [3n] vector field: [n].
std::vector<double> vector_magnitude(std::span<const double> v);

// Splits a part's displacement into its best-fit rigid motion (least squares
// over the part's nodes: rotation by the SVD of the cross-covariance, the
// Kabsch method) and the deformation that remains. Drawn displacement for
// scale s: rigid + s * deformation on the nodes of `rigid_nodes`, s * u
// elsewhere (the rail, slab: attached to the ground, no rigid motion to keep).
// Without this, a scale factor would fling the rolling wheel away from the
// rail, since its displacement holds metres of rolling.
struct DisplacementSplit {
  std::vector<double> drawn;        // [3n] displacement to draw with scale 1
  std::vector<double> deformation;  // [3n] u minus the rigid motion (u off the rigid set)
};
DisplacementSplit split_displacement(std::span<const double> x, std::span<const double> y, std::span<const double> z,
                                     std::span<const double> u, std::span<const std::uint8_t> rigid_nodes,
                                     double scale);

// Nodes used by the selected cells: 1 per node.
std::vector<std::uint8_t> nodes_of_cells(std::span<const std::int32_t> hex, std::size_t node_count,
                                         std::span<const std::uint8_t> selected);

}  // namespace rw::pictures
