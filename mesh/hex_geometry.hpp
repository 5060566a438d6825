// Geometry of one 8-node hexahedron in VTK order: faces with outward orientation,
// corner Jacobians, volume, edge lengths. Pure functions on the 8 corner points.
#pragma once

#include <array>

namespace rw::mesh {

using HexPoints = std::array<std::array<double, 3>, 8>;  // corner coordinates [m]

// Local faces, each counter-clockwise seen from outside for a positive hex.
inline constexpr int kHexFaces[6][4] = {{0, 4, 7, 3}, {1, 2, 6, 5}, {0, 1, 5, 4}, {3, 7, 6, 2}, {0, 3, 2, 1}, {4, 5, 6, 7}};
inline constexpr int kHexEdges[12][2] = {{0, 1}, {1, 2}, {2, 3}, {3, 0}, {4, 5}, {5, 6},
                                         {6, 7}, {7, 4}, {0, 4}, {1, 5}, {2, 6}, {3, 7}};

// det[e1 e2 e3] at corner c with the edges to its three neighbours (right-handed).
double corner_jacobian(const HexPoints& p, int c);
// Corner Jacobian divided by the three edge lengths (1 for a cube, <= 0 when inverted).
double corner_scaled_jacobian(const HexPoints& p, int c);
// Exact volume of the trilinear hexahedron (2x2x2 Gauss rule).
double hex_volume(const HexPoints& p);
// Area of a (possibly warped) quad face: half the norm of the diagonal cross product.
double face_area(const HexPoints& p, int face);
// Volume / largest face area: the explicit time-step length of the element.
double characteristic_length(const HexPoints& p);
// Smallest corner scaled Jacobian.
double min_scaled_jacobian(const HexPoints& p);
void edge_range(const HexPoints& p, double& min_edge, double& max_edge);

}  // namespace rw::mesh
