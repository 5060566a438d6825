// CN60 cross-section of the mesh against the published GB 60 kg/m values:
// area 77.45 cm2 (within 1 %), second moment about the horizontal centroidal axis
// 3217 cm4 (within 2 %), height 176, head width 73 and foot width 150 mm (0.1 mm).
// The section is measured on the mesh itself (the rail end face, un-rotated from
// the 1:40 cant), at the coarse preset and on the paper-preset section mesh.
#include "mesh/rail_profile.hpp"
#include "mesh/rail_section_mesh.hpp"
#include "mesh/section_levels.hpp"
#include "mesh/mesh_error.hpp"
#include "mesh_fixture.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace rw::mesh {
namespace {

struct SectionFigures {
  double area = 0, centroid_w = 0, second_moment = 0;
  double height = 0, head_width = 0, foot_width = 0;
};

// Polygon integrals over quads given as (v, w) corner lists.
SectionFigures figures(const std::vector<std::array<Vec2, 4>>& quads) {
  SectionFigures f;
  double sw = 0, sww = 0, wmin = 1e9, wmax = -1e9;
  for (const auto& q : quads) {
    for (int k = 0; k < 4; ++k) {
      const Vec2 a = q[k], b = q[(k + 1) % 4];
      const double cr = a.x() * b.y() - b.x() * a.y();
      f.area += cr / 2;
      sw += (a.y() + b.y()) * cr / 6;
      sww += (a.y() * a.y() + a.y() * b.y() + b.y() * b.y()) * cr / 12;
      wmin = std::min(wmin, a.y());
      wmax = std::max(wmax, a.y());
    }
  }
  f.centroid_w = sw / f.area;
  f.second_moment = sww - f.area * f.centroid_w * f.centroid_w;
  f.height = wmax - wmin;
  double head = 0, foot = 0;
  for (const auto& q : quads) {
    for (const Vec2& p : q) {
      if (p.y() > 0.12) head = std::max(head, std::abs(p.x()));
      if (p.y() < 0.02) foot = std::max(foot, std::abs(p.x()));
    }
  }
  f.head_width = 2 * head;
  f.foot_width = 2 * foot;
  return f;
}

void expect_published(const SectionFigures& f) {
  EXPECT_NEAR(f.area * 1e4, 77.45, 0.01 * 77.45) << "area [cm2]";
  EXPECT_NEAR(f.second_moment * 1e8, 3217.0, 0.02 * 3217.0) << "Ix [cm4]";
  EXPECT_NEAR(f.height * 1e3, 176.0, 0.1);
  EXPECT_NEAR(f.head_width * 1e3, 73.0, 0.1);
  EXPECT_NEAR(f.foot_width * 1e3, 150.0, 0.1);
}

TEST(RailProfile, Cn60SectionOfTheCoarseMesh) {
  const TrackModelMesh& m = test::coarse_mesh();
  const double c = std::cos(m.rail_cant_rad), s = std::sin(m.rail_cant_rad);
  std::vector<std::array<Vec2, 4>> quads;
  for (const auto& q : m.surfaces.at("rail_end_min_x").quads) {
    std::array<Vec2, 4> p;
    for (int k = 0; k < 4; ++k) {
      const Index n = q[3 - k];  // seen from +x so that the polygon is counter-clockwise in (v, w)
      p[k] = Vec2(m.y[n] * c - m.z[n] * s, m.y[n] * s + m.z[n] * c);
    }
    quads.push_back(p);
  }
  const SectionFigures f = figures(quads);
  expect_published(f);
  // Centroid: published 81.2 mm above the foot (W_foot = 3217 / 396); not a
  // requirement of the issue, checked loosely as a guard on the reconstruction.
  EXPECT_NEAR(f.centroid_w * 1e3, 81.2, 1.0);
}

TEST(RailProfile, Cn60SectionAtPaperResolution) {
  const RailSection sec = build_rail_section(rail_drawing("CN60"), {});
  const MeshControls m = mesh_preset("paper");
  const SectionMesh sm = mesh_rail_section(sec, {m.contact_size_m, m.section_size_m, m.grading_ratio, -0.008, 0.016,
                                                 0.004, m.fine_depth_m, surface_layer_for(m).rows});
  std::vector<std::array<Vec2, 4>> quads;
  for (const auto& q : sm.quads) quads.push_back({sm.nodes[q[0]], sm.nodes[q[1]], sm.nodes[q[2]], sm.nodes[q[3]]});
  expect_published(figures(quads));
}

TEST(RailProfile, CrownIsTheDrawingsArcs) {
  const RailSection sec = build_rail_section(rail_drawing("CN60"), {});
  // Crown top at 176 mm, R300 about the axis: drop v^2 / (2 R) near the top.
  EXPECT_NEAR(sec.crown_height(0.0), 0.176, 1e-12);
  EXPECT_NEAR(sec.crown_height(0.008), 0.176 - (300e-3 - std::sqrt(0.3 * 0.3 - 0.008 * 0.008)), 1e-12);
  // The head side starts at the end of the R13 arc, tangent to the 1:20 side.
  const RailSide& r = sec.side[1];
  const Vec2 d = (r.side_top - r.jaw_corner).normalized();
  EXPECT_NEAR(-d.x() / d.y(), 1.0 / 20.0, 1e-9);
  EXPECT_NEAR(r.jaw_corner.x(), 0.0365, 1e-12);
}

TEST(RailProfile, MeasuredCrownReplacesTheDrawingsCrown) {
  const RailSection nominal = build_rail_section(rail_drawing("CN60"), {});
  // A worn crown: the nominal crown lowered by 0.5 mm, sampled every 2 mm.
  std::vector<Point2> pts;
  for (double v = -0.038; v <= 0.0381; v += 0.002) pts.push_back({v, nominal.crown_height(v) - 0.5e-3});
  const RailSection worn = build_rail_section(rail_drawing("CN60"), pts);
  EXPECT_NEAR(worn.crown_height(0.0), 0.176 - 0.5e-3, 2e-6);
  EXPECT_NEAR(worn.crown_height(0.01), nominal.crown_height(0.01) - 0.5e-3, 5e-6);
  std::vector<Point2> narrow{{-0.01, 0.176}, {0.0, 0.176}, {0.01, 0.176}};
  EXPECT_THROW(build_rail_section(rail_drawing("CN60"), narrow), MeshError);
}

TEST(RailProfile, UnknownProfileNamesTheAvailableOnes) {
  try {
    rail_drawing("UIC60");
    FAIL();
  } catch (const MeshError& e) {
    EXPECT_NE(std::string(e.what()).find("CN60"), std::string::npos);
  }
}

}  // namespace
}  // namespace rw::mesh
