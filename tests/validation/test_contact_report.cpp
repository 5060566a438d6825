// The pieces of the static contact report that need no settling:
//  - fit_hertz_ellipse recovers Hertz's ellipse from exact Hertz pressures sampled on a
//    1 mm grid (p^2 is quadratic inside the patch: the fit is exact up to rounding), with
//    an off-grid centre, and refuses an unresolved patch;
//  - the Hertz case's radii from its profiles are the published ones: CN60 crown R300
//    (GB/T 2585), the cone's flat transverse section, the 0.43 m rolling radius on a 1:40
//    slope.
#include "cases/config/case_loader.hpp"
#include "cases/contact_report/contact_report.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

namespace rw {
namespace {

const std::string kCase = std::string(RAILWELD_SOURCE_DIR) + "/cases/validation/hertz.toml";

std::vector<PressureSample> hertz_grid(double xc, double vc, double a, double b, double p0, double h) {
  std::vector<PressureSample> s;
  for (int i = -20; i <= 20; ++i)
    for (int j = -20; j <= 20; ++j) {
      const double x = i * h, v = j * h;
      const double r = 1 - std::pow((x - xc) / a, 2) - std::pow((v - vc) / b, 2);
      s.push_back({x, v, r > 0 ? p0 * std::sqrt(r) : 0.0});
    }
  return s;
}

TEST(ContactReport, EllipseFitRecoversHertz) {
  const double a = 6.154e-3, b = 4.840e-3, p0 = 1.1007e9;
  const std::vector<PressureSample> s = hertz_grid(0.3e-3, -0.2e-3, a, b, p0, 1e-3);
  const HertzEllipseFit f = fit_hertz_ellipse(s, kPatchFitFloor * p0);
  EXPECT_NEAR(f.a, a, 1e-9 * a);
  EXPECT_NEAR(f.b, b, 1e-9 * b);
  EXPECT_NEAR(f.p0, p0, 1e-9 * p0);
  EXPECT_NEAR(f.xc, 0.3e-3, 1e-12);
  EXPECT_NEAR(f.vc, -0.2e-3, 1e-12);
  EXPECT_LT(f.rms, 1e-9);
  EXPECT_GT(f.samples, 80);
  // A patch two nodes wide is refused, not fitted.
  EXPECT_THROW(fit_hertz_ellipse(hertz_grid(0, 0, a, b, p0, 5e-3), kPatchFitFloor * p0), std::runtime_error);
}

TEST(ContactReport, HertzCaseRadiiAreThePublishedOnes) {
  const CaseLoad l = load_case(kCase, {{"mesh.contact_size_m", "0.005", "", {}}});  // radii only: any mesh
  ASSERT_TRUE(l.ok()) << l.errors.front();
  const TrackModel tm = assemble_track_model(l.config);
  const ContactRadii r = contact_radii(l.config, tm);
  EXPECT_NEAR(r.rail_crown, 0.300, 1e-6);
  EXPECT_EQ(r.wheel_transverse, std::numeric_limits<double>::infinity());
  EXPECT_NEAR(r.wheel_rolling, 0.43 * std::sqrt(1 + 1.0 / 1600), 1e-9);
  EXPECT_NEAR(r.rail_contact_v, 0.0, 1e-4);  // 1:40 on the 1:40 cant: the crown centre
  EXPECT_NEAR(r.wheel_contact_a, 0.0, 1e-4);
  const HertzReference h = hertz_reference(l.config, r, 68670.0);
  EXPECT_GT(h.contact.semi_axis_x, h.contact.semi_axis_y);  // the wheel's 0.43 m along x is flatter than R300 across
}

// The summary members: the keys in order, an infinite radius (the cone) as null.
TEST(ContactReport, JsonMembers) {
  ContactReport r;
  r.contact = {71.5, 6.3, 4.9, 1080, 670, 2.5, std::numeric_limits<double>::infinity(), 300};
  r.hertz = {71.5, 6.2, 4.88, 1115, 690, 2.63, std::numeric_limits<double>::infinity(), 300};
  EXPECT_EQ(contact_report_json(r, 2),
            "  \"contact\": {\"force_kN\": 71.5, \"a_mm\": 6.3, \"b_mm\": 4.9, \"p0_MPa\": 1080, \"vm_max_MPa\": 670, "
            "\"vm_depth_mm\": 2.5, \"wheel_transverse_radius_mm\": null, \"rail_crown_radius_mm\": 300},\n"
            "  \"hertz\": {\"force_kN\": 71.5, \"a_mm\": 6.2, \"b_mm\": 4.88, \"p0_MPa\": 1115, \"vm_max_MPa\": 690, "
            "\"vm_depth_mm\": 2.63, \"wheel_transverse_radius_mm\": null, \"rail_crown_radius_mm\": 300}");
}

}  // namespace
}  // namespace rw
