// Field preparation against hand-computed references: volumes of boxes and a
// sheared hexahedron, the volume-weighted nodal average of two cells, and the
// rigid-motion split of a rotated and translated body (its deformation must
// vanish to rounding, and a scale factor must then not move it).
#include "cases/pictures/hex_fields.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace rw::pictures {
namespace {

// Two boxes along x: [0,1]x[0,1]x[0,1] and [1,3]x[0,1]x[0,1] (volumes 1 and 2).
struct TwoBoxes {
  std::vector<double> x{0, 1, 1, 0, 0, 1, 1, 0, 3, 3, 3, 3}, y{0, 0, 1, 1, 0, 0, 1, 1, 0, 1, 0, 1},
      z{0, 0, 0, 0, 1, 1, 1, 1, 0, 0, 1, 1};
  std::vector<std::int32_t> hex{0, 1, 2, 3, 4, 5, 6, 7, 1, 8, 9, 2, 5, 10, 11, 6};
};

TEST(HexFields, CellVolumesAreExact) {
  TwoBoxes b;
  const std::vector<double> v = cell_volumes(b.x, b.y, b.z, b.hex);
  EXPECT_DOUBLE_EQ(v[0], 1.0);
  EXPECT_DOUBLE_EQ(v[1], 2.0);
  // Shearing the top face by 0.5 along x keeps the volume (Cavalieri).
  for (int i : {4, 5, 6, 7}) b.x[static_cast<std::size_t>(i)] += 0.5;
  EXPECT_NEAR(cell_volumes(b.x, b.y, b.z, b.hex)[0], 1.0, 1e-15);
}

TEST(HexFields, NodalAverageIsVolumeWeighted) {
  TwoBoxes b;
  const std::vector<double> v = cell_volumes(b.x, b.y, b.z, b.hex);
  const std::vector<double> f{100.0, 400.0};
  const std::vector<std::uint8_t> both{1, 1}, first{1, 0};
  const std::vector<double> avg = nodal_average(b.hex, 12, f, v, both);
  EXPECT_DOUBLE_EQ(avg[0], 100.0);                         // only cell 0
  EXPECT_DOUBLE_EQ(avg[8], 400.0);                         // only cell 1
  EXPECT_DOUBLE_EQ(avg[1], (1 * 100.0 + 2 * 400.0) / 3);   // shared face: (V0 f0 + V1 f1) / (V0 + V1) = 300
  const std::vector<double> one = nodal_average(b.hex, 12, f, v, first);
  EXPECT_DOUBLE_EQ(one[1], 100.0);
  EXPECT_DOUBLE_EQ(one[8], 0.0);  // no selected cell
  EXPECT_THROW(nodal_average(b.hex, 12, std::vector<double>{1.0}, v, both), std::invalid_argument);
}

TEST(HexFields, SelectsCellsByPart) {
  const std::vector<double> part{0, 1, 3, 2, 3};
  const int wanted[] = {0, 3};
  EXPECT_EQ(select_cells(part, wanted), (std::vector<std::uint8_t>{1, 0, 1, 0, 1}));
  TwoBoxes b;
  EXPECT_EQ(nodes_of_cells(b.hex, 12, std::vector<std::uint8_t>{0, 1}),
            (std::vector<std::uint8_t>{0, 1, 1, 0, 0, 1, 1, 0, 1, 1, 1, 1}));
}

TEST(HexFields, RigidMotionIsSplitOff) {
  // A ring of points rotated by 0.9 rad about +y through (0, 0, 0.43) and moved 0.4 m along x.
  std::vector<double> x, y, z, u;
  const double phi = 0.9;
  for (int i = 0; i < 40; ++i) {
    const double a = 0.157 * i, r = 0.33 + 0.01 * (i % 5);
    x.push_back(r * std::sin(a));
    y.push_back(0.01 * (i % 3));
    z.push_back(0.43 - r * std::cos(a));
  }
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double rx = x[i], rz = z[i] - 0.43;
    u.push_back(0.4 + std::cos(phi) * rx + std::sin(phi) * rz - x[i]);
    u.push_back(0.0);
    u.push_back(0.43 - std::sin(phi) * rx + std::cos(phi) * rz - z[i]);
  }
  std::vector<std::uint8_t> rigid(x.size(), 1);
  const DisplacementSplit s = split_displacement(x, y, z, u, rigid, 50.0);
  for (std::size_t i = 0; i < u.size(); ++i) {
    EXPECT_NEAR(s.deformation[i], 0.0, 1e-14);
    EXPECT_NEAR(s.drawn[i], u[i], 1e-12);  // scale 50 on zero deformation changes nothing
  }
  // Add a deformation of 1 mm on one node: it is what the scale magnifies (the fit moves a little).
  u[3 * 7 + 2] += 1e-3;
  const DisplacementSplit d = split_displacement(x, y, z, u, rigid, 10.0);
  EXPECT_NEAR(d.deformation[3 * 7 + 2], 1e-3, 1e-4);
  // Off the rigid set the displacement is simply scaled.
  rigid.assign(x.size(), 0);
  const DisplacementSplit off = split_displacement(x, y, z, u, rigid, 2.0);
  EXPECT_EQ(off.drawn[5], 2.0 * u[5]);
  EXPECT_EQ(off.deformation, u);
}

TEST(HexFields, VectorMagnitude) {
  EXPECT_EQ(vector_magnitude(std::vector<double>{3, 4, 0, 0, 0, -2}), (std::vector<double>{5, 2}));
}

}  // namespace
}  // namespace rw::pictures
