// rw::sweep::fit_law on synthetic data: exact recovery of known coefficients,
// the refusals, and fit.json. (check_fit.py compares R and the standard
// errors with numpy.)
#include "cases/pictures/json_reader.hpp"
#include "cases/sweep/law_fit.hpp"

#include <gtest/gtest.h>

namespace rw::sweep {
namespace {

constexpr double kA = 60.0, kB = 150.0, kC = 0.08, kD = 0.9;

std::vector<FitPoint> exact_points() {
  std::vector<FitPoint> pts;
  for (double d : {0.1, 0.2, 0.3})
    for (double v : {250.0, 300.0, 350.0, 400.0})
      pts.push_back({"run", d, v, kA + kB * d + kC * v + kD * d * v});
  return pts;
}

TEST(LawFit, RecoversKnownCoefficientsFromExactData) {
  const LawFit fit = fit_law("F_max", exact_points());
  ASSERT_TRUE(fit.fitted) << fit.reason;
  // Exact data: a double-precision QR solve with condition number ~1e5 is
  // exact to ~1e-11 relative; 1e-9 of each coefficient's size is far below
  // anything physical and far above rounding.
  EXPECT_NEAR(fit.coef[0], kA, 1e-9 * kA);
  EXPECT_NEAR(fit.coef[1], kB, 1e-9 * kB);
  EXPECT_NEAR(fit.coef[2], kC, 1e-9 * kC);
  EXPECT_NEAR(fit.coef[3], kD, 1e-9 * kD);
  ASSERT_TRUE(fit.R.has_value());
  EXPECT_NEAR(*fit.R, 1.0, 1e-12);
  for (double se : fit.std_error) EXPECT_LT(se, 1e-8);
  ASSERT_EQ(fit.residual_kN.size(), 12u);
  for (double r : fit.residual_kN) EXPECT_LT(std::abs(r), 1e-9);
  EXPECT_NEAR(fit.eval(0.25, 320), kA + kB * 0.25 + kC * 320 + kD * 0.25 * 320, 1e-9);
}

TEST(LawFit, ResidualsAreMeasuredMinusFitted) {
  std::vector<FitPoint> pts = exact_points();
  pts[5].force_kN += 4.0;  // one outlier: the fit moves, the residuals still sum to zero (intercept)
  const LawFit fit = fit_law("F_max", pts);
  ASSERT_TRUE(fit.fitted);
  double sum = 0;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    EXPECT_NEAR(fit.residual_kN[i], pts[i].force_kN - fit.eval(pts[i].depth_mm, pts[i].speed_kmh), 1e-9);
    sum += fit.residual_kN[i];
  }
  EXPECT_NEAR(sum, 0.0, 1e-9);
  EXPECT_GT(fit.residual_kN[5], 0.0);
  EXPECT_LT(*fit.R, 1.0);
}

TEST(LawFit, RefusesTooFewRuns) {
  std::vector<FitPoint> pts = exact_points();
  pts.resize(4);
  const LawFit fit = fit_law("P2", pts);
  EXPECT_FALSE(fit.fitted);
  EXPECT_NE(fit.reason.find("need at least 5"), std::string::npos) << fit.reason;
  EXPECT_NE(law_text(fit).find("P2: not fitted"), std::string::npos);
}

TEST(LawFit, RefusesASingleDepth) {
  std::vector<FitPoint> pts;
  for (double v : {250.0, 300.0, 350.0, 400.0, 450.0}) pts.push_back({"x", 0.2, v, 100 + v / 10});
  const LawFit fit = fit_law("F_max", pts);
  EXPECT_FALSE(fit.fitted);
  EXPECT_NE(fit.reason.find("1 weld depth(s)"), std::string::npos) << fit.reason;
}

TEST(LawFit, JsonHoldsTheFit) {
  const LawFit fit = fit_law("F_max", exact_points());
  const LawFit refused = fit_law("P2", {});
  const pictures::JsonValue j = pictures::parse_json(fit_json({fit, refused}, 250.0), "fit.json");
  EXPECT_EQ(*j.at_path("min_speed_kmh")->number(), 250.0);
  const auto& fits = *std::get<std::shared_ptr<pictures::JsonArray>>(j.at_path("fits")->v);
  ASSERT_EQ(fits.size(), 2u);
  EXPECT_NEAR(*fits[0].at_path("coefficients.d_kN_per_mm_kmh")->number(), kD, 1e-9);
  EXPECT_NEAR(*fits[0].at_path("R")->number(), 1.0, 1e-12);
  const auto& pts = *std::get<std::shared_ptr<pictures::JsonArray>>(fits[0].at_path("points")->v);
  EXPECT_EQ(pts.size(), 12u);
  EXPECT_EQ(std::get<bool>(fits[1].at_path("fitted")->v), false);
  EXPECT_NE(std::get<std::string>(fits[1].at_path("reason")->v).find("0 complete runs with P2"), std::string::npos);
}

}  // namespace
}  // namespace rw::sweep
