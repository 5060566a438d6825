// Image-regression tests: fixed synthetic scenes and plots compared with the
// baselines in tests/render/baselines (see image_regression.hpp), and the
// comparison's teeth — a slightly changed field, colour map or camera must
// fail against the same baseline with the same tolerance.
#include "render/contour_frame.hpp"
#include "render/contour_plot.hpp"
#include "render/force_plot.hpp"
#include "render/surface_plot.hpp"
#include "tests/render/image_regression.hpp"
#include "tests/render/synthetic_scenes.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace rw {
namespace {

using test::matches_baseline;

constexpr int kWidth = 320, kHeight = 240;

SurfaceRenderer& renderer() {
  static SurfaceRenderer r;
  return r;
}

Font& font() {
  static Font f = Font::load_default();
  return f;
}

Image frame(const test::SceneKnobs& knobs, const std::string& preset) {
  const test::WheelRail w = test::make_wheel_rail(knobs, preset == "section");
  return render_contour_frame(renderer(), font(), w.frame(preset, kWidth, kHeight));
}

// Three synthetic force histories over a cosine weld bump (not solver output).
LinePlot synthetic_force_plot() {
  std::vector<ForceRun> runs;
  for (int r = 0; r < 3; ++r) {
    ForceRun run;
    run.label = std::to_string(200 + 100 * r) + " km/h";
    for (int i = 0; i <= 400; ++i) {
      const double x = -0.2 + 0.8 * i / 400.0;
      const auto g = [x](double c, double w) { return std::exp(-std::pow((x - c) / w, 2)); };
      run.position_m.push_back(x);
      run.force_N.push_back(170e3 + (60e3 + 30e3 * r) * g(0.01, 0.008) + (30e3 + 10e3 * r) * g(0.06 + 0.01 * r, 0.03) -
                            (25e3 + 8e3 * r) * g(0.12, 0.03));
    }
    runs.push_back(run);
  }
  WeldProfile weld;
  for (int i = 0; i <= 100; ++i) {
    const double x = -0.2 + 0.8 * i / 100.0;
    weld.position_m.push_back(x);
    weld.height_mm.push_back(std::fabs(x) < 0.05 ? 0.1 * (1 + std::cos(std::numbers::pi * x / 0.05)) : 0.0);
  }
  // Peaks of the fastest run, found here as railweld's caller would.
  const ForceRun& fast = runs.back();
  std::size_t hi = 0, lo = 0;
  for (std::size_t i = 0; i < fast.force_N.size(); ++i) {
    if (fast.force_N[i] > fast.force_N[hi]) hi = i;
    if (fast.force_N[i] < fast.force_N[lo]) lo = i;
  }
  return make_force_plot("Wheel over a 0.2 mm weld", runs,
                         {{"P1", fast.position_m[hi], fast.force_N[hi], 2}, {"min", fast.position_m[lo], fast.force_N[lo], 2}},
                         weld);
}

GridField sweep_field() {
  GridField g;
  for (int i = 0; i <= 10; ++i) g.x.push_back(0.05 + 0.025 * i);
  for (int j = 0; j <= 8; ++j) g.y.push_back(200 + 25 * j);
  for (double v : g.y)
    for (double d : g.x) g.values.push_back(1 + 6 * d * std::pow(v / 300, 1.5));
  return g;
}

TEST(RegressionImages, WheelRailOverview) { EXPECT_TRUE(matches_baseline(frame({}, "overview"), "wheel_rail_overview")); }
TEST(RegressionImages, WheelRailContact) { EXPECT_TRUE(matches_baseline(frame({}, "contact"), "wheel_rail_contact")); }
TEST(RegressionImages, WheelRailSection) { EXPECT_TRUE(matches_baseline(frame({}, "section"), "wheel_rail_section")); }

TEST(RegressionImages, ForcePlot) {
  EXPECT_TRUE(matches_baseline(render_line_plot(synthetic_force_plot(), font(), kWidth, kHeight), "force_plot"));
}

TEST(RegressionImages, ContourPlot) {
  ContourPlot p;
  p.title = "P1 / static load";
  p.x_axis.label = "Weld depth D [mm]";
  p.y_axis.label = "Speed V [km/h]";
  p.field = sweep_field();
  p.color_map = make_color_map("fe_classic", 10, 1.0, 3.5);
  p.legend.title = "P1/Q";
  p.highlight_levels = {2.5};
  for (int k = 0; k < 5; ++k) p.points.push_back({"", 0.1 + 0.04 * k, 220.0 + 30 * k, Marker::circle, kBlack});
  EXPECT_TRUE(matches_baseline(render_contour_plot(p, font(), kWidth, kHeight), "contour_plot"));
}

TEST(RegressionImages, SurfacePlot) {
  SurfacePlot p;
  p.x_axis.label = "D [mm]";
  p.y_axis.label = "V [km/h]";
  p.z_axis.label = "P1 [kN]";
  p.field = sweep_field();
  for (double& v : p.field.values) v *= 100;
  p.color_map = make_color_map("fe_classic", 10, 100, 350);
  p.legend.title = "P1";
  p.legend.unit = "kN";
  for (int k = 0; k < 6; ++k) {
    const double d = 0.06 + 0.04 * k, v = 210 + 28 * k;
    p.points.push_back({d, v, 100 * (1 + 6 * d * std::pow(v / 300, 1.5)) + (k % 2 ? 8 : -8), kBlack});
  }
  EXPECT_TRUE(matches_baseline(render_surface_plot(p, font(), kWidth, kHeight), "surface_plot"));
}

// The teeth: each perturbation must be caught with the regression tolerance.
void expect_rejected(const Image& changed, const std::string& baseline, const char* what) {
  const auto r = test::compare_with_baselines(changed, baseline, test::regression_tolerance());
  ASSERT_TRUE(r.has_value()) << "baseline " << baseline << " missing";
  ::testing::Test::RecordProperty("different_percent", std::to_string(100 * r->fraction));
  EXPECT_FALSE(r->match) << what << " changed only " << 100 * r->fraction << " % of the pixels";
}

TEST(RegressionTeeth, FieldShiftedByHalfABandIsCaught) {
  test::SceneKnobs k;
  k.field_shift = 0.04;  // 0.48 of a band width (1/12)
  expect_rejected(frame(k, "section"), "wheel_rail_section", "shifting the field by 4 % of its range");
}

TEST(RegressionTeeth, OneBandLessIsCaught) {
  test::SceneKnobs k;
  k.bands = 11;
  expect_rejected(frame(k, "section"), "wheel_rail_section", "11 instead of 12 bands");
}

TEST(RegressionTeeth, OtherPaletteIsCaught) {
  test::SceneKnobs k;
  k.palette = "cool_warm";
  expect_rejected(frame(k, "section"), "wheel_rail_section", "the cool_warm palette");
}

TEST(RegressionTeeth, CameraTurnedTwoDegreesIsCaught) {
  test::SceneKnobs k;
  k.camera_turn_deg = 2.0;
  expect_rejected(frame(k, "overview"), "wheel_rail_overview", "turning the camera by 2 deg");
}

}  // namespace
}  // namespace rw
