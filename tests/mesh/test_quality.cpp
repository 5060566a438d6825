// Mesh quality for the presets and for random valid parameters (fixed seed):
// building succeeds only if every corner Jacobian of every element is positive
// (the builder throws otherwise); the scaled Jacobian, neighbour size ratio and the
// contact-zone sizes are checked against the requested controls. Impossible
// parameters are rejected with a MeshError naming the parameter.
#include "mesh/mesh_error.hpp"
#include "mesh_fixture.hpp"

#include <gtest/gtest.h>

#include <random>

namespace rw::mesh {
namespace {

// min_length: smallest admissible characteristic length (the explicit time-step
// length) as a fraction of the contact size. The presets use 0.45: by design the
// level-0 skin elements at the rail head sides (and the flange) are about half the
// contact size thin (measured 0.486 coarse, 0.498 medium, 0.501 paper), so 0.45
// allows at most ~10 % of time step below those and catches any transition template
// or grading that makes markedly thinner elements.
void expect_good(const TrackModelMesh& m, const MeshControls& c, double min_length) {
  const MeshQuality& q = m.quality;
  EXPECT_GT(q.min_scaled_jacobian, 0.3);
  EXPECT_LE(q.max_neighbour_ratio_x, c.grading_ratio * (1 + 1e-9));
  EXPECT_LE(q.rail_fine_size_m, c.contact_size_m * 1.01);
  EXPECT_LE(q.wheel_fine_size_m, c.contact_size_m * 1.01);
  EXPECT_GT(q.rail_fine_size_m, c.contact_size_m * 0.5);
  EXPECT_GT(q.min_characteristic_length_m, min_length * c.contact_size_m);
  // Materials are contiguous element ranges in id order.
  Index next = 0;
  for (const ElementBlock& b : m.blocks) {
    EXPECT_EQ(b.begin, next);
    for (Index e = b.begin; e < b.end; ++e) ASSERT_EQ(m.material[e], b.material);
    next = b.end;
  }
  EXPECT_EQ(next, static_cast<Index>(m.element_count()));
}

TEST(Quality, CoarsePresetStaysUnder60kElements) {
  const TrackModelMesh& m = test::coarse_mesh();
  EXPECT_LE(m.element_count(), 60000u);
  expect_good(m, mesh_preset("coarse"), 0.45);
}

TEST(Quality, MediumPreset) {
  TrackModelParams p;
  p.mesh = mesh_preset("medium");
  expect_good(build_track_model_mesh(p), p.mesh, 0.45);
}

// The paper preset (~1.1M elements) takes a few seconds in Release; unoptimised
// sanitizer builds take about a minute, so it is skipped there (its code paths are
// those of the coarse and medium presets, which do run under the sanitizers).
TEST(Quality, PaperPreset) {
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_UNDEFINED__)
  GTEST_SKIP() << "paper preset not built under sanitizers";
#endif
  TrackModelParams p;
  p.mesh = mesh_preset("paper");
  const TrackModelMesh m = build_track_model_mesh(p);
  expect_good(m, p.mesh, 0.45);
  EXPECT_GT(m.node_count(), 800000u);
}

TEST(Quality, RandomValidParameters) {
  std::mt19937 rng(20240611);
  auto uni = [&](double a, double b) { return std::uniform_real_distribution<double>(a, b)(rng); };
  for (int trial = 0; trial < 10; ++trial) {
    TrackModelParams p;
    p.mesh = mesh_preset("coarse");
    p.mesh.contact_size_m = uni(4e-3, 7e-3);
    p.mesh.path_size_m = uni(p.mesh.contact_size_m, kMaxPathToContact * p.mesh.contact_size_m);
    p.mesh.section_size_m = uni(std::max(0.015, p.mesh.contact_size_m), 0.03);
    p.mesh.coarse_size_m = uni(std::max(p.mesh.path_size_m, 0.06), 0.15);
    p.mesh.grading_ratio = uni(1.15, 1.4);
    p.mesh.fine_zone_start_m = uni(-0.3, -0.05);
    p.mesh.fine_zone_end_m = uni(0.05, 0.4);
    p.mesh.fine_band_half_width_m = uni(0.004, 0.009);
    p.mesh.fine_depth_m = uni(p.mesh.contact_size_m, 2 * p.mesh.contact_size_m);
    p.rail.length_m = uni(3.0, 6.0);
    p.rail.inclination_denominator = trial % 3 == 0 ? 0.0 : uni(20, 40);
    p.run.start_x_m = uni(-0.6, -0.2);
    p.run.end_x_m = uni(0.3, 0.8);
    p.weld.band_width_m = uni(0.02, 0.05);
    p.weld.short_wave_depth_m = uni(0.05e-3, 0.4e-3);
    p.weld.long_wave_depth_m = uni(0, 0.2e-3);
    p.weld.short_wavelength_m = uni(0.05, 0.2);
    p.fasteners.spacing_m = uni(0.55, 0.7);
    p.fasteners.weld_offset_m = uni(0.0, 0.6);
    p.fasteners.pad_length_m = uni(0.12, 0.2);
    p.slab.thickness_m = uni(0.15, 0.3);
    p.wheel.rolling_radius_m = uni(0.40, 0.46);
    p.wheel.rim_thickness_m = uni(0.05, 0.07);
    p.wheel.web_thickness_m = uni(0.025, 0.04);
    p.wheel.hub_width_m = uni(0.15, 0.2);
    SCOPED_TRACE("trial " + std::to_string(trial));
    TrackModelMesh m;
    ASSERT_NO_THROW(m = build_track_model_mesh(p));
    // Random heads can leave narrow head-side blocks (a wide fine band cut at the
    // head centre): a quarter of the contact size is the floor there.
    expect_good(m, p.mesh, 0.25);
  }
}

void expect_rejected(TrackModelParams p, const std::string& name) {
  try {
    build_track_model_mesh(p);
    FAIL() << "accepted invalid " << name;
  } catch (const MeshError& e) {
    EXPECT_NE(std::string(e.what()).find(name), std::string::npos) << e.what();
  }
}

TEST(Quality, RejectsImpossibleParameters) {
  const TrackModelParams ok = test::coarse_params();
  TrackModelParams p = ok;
  p.mesh.contact_size_m = -1e-3;
  expect_rejected(p, "mesh.contact_size_m");
  p = ok;
  p.slab.thickness_m = -0.2;
  expect_rejected(p, "slab.thickness_m");
  p = ok;
  p.weld.band_width_m = 7.0;  // longer than the 6 m rail
  expect_rejected(p, "weld.band_width_m");
  p = ok;
  p.mesh.contact_size_m = 0.08;  // larger than the 73 mm rail head
  expect_rejected(p, "mesh.contact_size_m");
  p = ok;
  p.run.end_x_m = -0.6;
  expect_rejected(p, "run.end_x_m");
  p = ok;
  p.weld.short_wavelength_m = 2.0;
  expect_rejected(p, "weld.short_wavelength_m");
  p = ok;
  p.wheel.profile = "LMA";
  expect_rejected(p, "wheel.profile");
  p = ok;
  p.mesh.path_size_m = 2.5 * p.mesh.contact_size_m;
  expect_rejected(p, "mesh.path_size_m");
  p = ok;
  p.mesh.grading_ratio = 1.0;
  expect_rejected(p, "mesh.grading_ratio");
  p = ok;
  p.wheel.rolling_circle_from_back_m = 0.06;  // S1002's back face is 70 mm away
  expect_rejected(p, "wheel.rolling_circle_from_back_m");
}

}  // namespace
}  // namespace rw::mesh
