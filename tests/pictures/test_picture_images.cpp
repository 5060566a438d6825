// Image regression of the scene building on a fixed synthetic run (mesh and
// analytic fields of synthetic_run.hpp; no solver): the overview, contact,
// section and weld views and the force plot, 320x240, against
// tests/pictures/baselines with render's tolerance (tests/render/image_regression.hpp).
// Teeth: a slightly changed field, scale or cut must fail the comparison.
#include "cases/pictures/force_history_plot.hpp"
#include "cases/pictures/picture_scene.hpp"
#include "cases/pictures/run_folder.hpp"
#include "render/line_plot.hpp"
#include "tests/pictures/synthetic_run.hpp"
#include "tests/render/image_regression.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <numbers>

namespace rw::pictures {
namespace {

namespace fs = std::filesystem;

struct Fixture {
  RunFolder run;
  VtuMesh file;
  std::unique_ptr<RunMesh> mesh;
  SurfaceRenderer renderer;
  Font font = Font::load_default();

  Fixture() {
    const fs::path d = test::fresh_temp_dir("images_run");
    test::write_synthetic_run(d, test::make_small_track_mesh(), test::SyntheticRun{});
    run = open_run_folder(d);
    file = read_vtu(run.fields[4].file);  // wheel at x = 0, over the weld
    mesh = std::make_unique<RunMesh>(file, false);
  }
  Image picture(View v, double scale_max = 700e6, PictureField field = PictureField::kVonMises,
                std::size_t frame = 4) {
    const FrameFields f = prepare_frame(*mesh, frame == 4 ? file : read_vtu(run.fields[frame].file), field, 1.0);
    PictureSpec s;
    s.view = v;
    s.field = field;
    s.width = 320;
    s.height = 240;
    s.scale_max = scale_max;
    s.title = {"synthetic", "", 300.0, 0.2, run.fields[frame].x_m, run.fields[frame].time_s};
    return render_picture(renderer, font, *mesh, f, s);
  }
};

Fixture& fixture() {
  static Fixture f;
  return f;
}

TEST(PictureImages, Overview) { EXPECT_TRUE(test::matches_baseline(fixture().picture(View::kOverview), "overview")); }
TEST(PictureImages, Contact) { EXPECT_TRUE(test::matches_baseline(fixture().picture(View::kContact), "contact")); }
TEST(PictureImages, Section) { EXPECT_TRUE(test::matches_baseline(fixture().picture(View::kSection), "section")); }
TEST(PictureImages, WeldAfterThePass) {
  EXPECT_TRUE(test::matches_baseline(fixture().picture(View::kWeld, 300e6, PictureField::kVonMises, 8), "weld_after"));
}
TEST(PictureImages, ForcePlot) {
  EXPECT_TRUE(test::matches_baseline(render_line_plot(run_force_plot(fixture().run), fixture().font, 320, 240),
                                     "force_plot"));
}

TEST(PictureImages, ForceOverlayOfSeveralRuns) {
  // Three histories (the synthetic one with its dynamic part scaled by 0.6, 1, 1.4) and the case's weld underneath.
  std::vector<OverlayRun> runs;
  for (double k : {0.6, 1.0, 1.4}) {
    OverlayRun r{std::to_string(static_cast<int>(300 * k)) + " km/h", fixture().run.history};
    for (double& f : r.history.fz_N) f = 70e3 + k * (f - 70e3);
    runs.push_back(std::move(r));
  }
  const LinePlot p = overlay_force_plot("Speed comparison, weld 0.20 mm", runs, &fixture().run.config);
  ASSERT_EQ(p.series.size(), 3u);
  EXPECT_EQ(p.series[2].label, "420 km/h");
  EXPECT_TRUE(test::matches_baseline(render_line_plot(p, fixture().font, 320, 240), "force_overlay"));
  EXPECT_THROW(overlay_force_plot("none", {}, nullptr), std::invalid_argument);
}

TEST(PictureImages, ContactFindsThePatchCentre) {
  Fixture& fx = fixture();
  const FrameFields f = prepare_frame(*fx.mesh, fx.file, PictureField::kVonMises, 1.0);
  EXPECT_TRUE(f.contact_from_pressure);
  // The synthetic pressure is symmetric about the wheel's x (0 at frame 4) and y = 0.
  // Sampled at the wheel nodes, whose rolled positions are not symmetric about
  // x = 0: the centroid is within half the circumferential spacing (22.5 mm).
  EXPECT_NEAR(f.contact.x, 0.0, 0.5 * 2 * std::numbers::pi * 0.43 / 120);
  EXPECT_NEAR(f.contact.y, 0.0, 1e-9);
  EXPECT_NEAR(f.contact.z, 0.176, 2e-3);
}

TEST(PictureImagesTeeth, ChangedInputsFail) {
  Fixture& fx = fixture();
  // 5 % lower colour-scale top: band borders move.
  EXPECT_FALSE(test::matches_baseline(fx.picture(View::kSection, 665e6), "section"));
  // Another field on the same view.
  EXPECT_FALSE(test::matches_baseline(fx.picture(View::kContact, 700e6, PictureField::kPlasticStrain), "contact"));
  // The next field output (the wheel 50 mm on).
  EXPECT_FALSE(test::matches_baseline(fx.picture(View::kOverview, 700e6, PictureField::kVonMises, 5), "overview"));
}

}  // namespace
}  // namespace rw::pictures
