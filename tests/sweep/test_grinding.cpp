// The grinding rule on hand-made result tables: a limit inside the grid,
// every depth passing, none passing, contact loss, a force exactly at the
// limit, non-monotone data, incomplete runs, an empty band, shared band edges.
#include "cases/sweep/grinding.hpp"

#include <gtest/gtest.h>

#include <cstdio>

namespace rw::sweep {
namespace {

constexpr double kLimit = 170.0;
const std::vector<GrindingBand> kBands = {{200, 250}, {250, 350}};

RunResult run(double v, double d, double max_kN, bool lost = false, const char* status = "complete") {
  RunResult r;
  char id[64];
  std::snprintf(id, sizeof id, "V%g_D%g", v, d);
  r.id = id;
  r.status = status;
  r.speed_kmh = v;
  r.weld_depth_mm = d;
  if (r.complete()) {
    r.max_kN = max_kN;
    r.contact_lost = lost;
    r.contact_loss_length_m = lost ? 0.004 : 0.0;
  }
  return r;
}

// A 3 x 3 grid, 250..350 km/h x 0.1..0.3 mm, every run at `base` kN unless changed.
std::vector<RunResult> grid(double base = 120) {
  std::vector<RunResult> t;
  for (double v : {250.0, 300.0, 350.0})
    for (double d : {0.1, 0.2, 0.3}) t.push_back(run(v, d, base + v / 10 + 20 * d));
  return t;
}

RunResult& at(std::vector<RunResult>& t, double v, double d) {
  for (RunResult& r : t)
    if (r.speed_kmh == v && r.weld_depth_mm == d) return r;
  throw std::logic_error("no such run");
}

bool has(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

TEST(Grinding, LimitInsideTheGrid) {
  auto t = grid();
  at(t, 350, 0.3).max_kN = 182.4;
  const auto v = grinding_verdicts(t, {{250, 350}}, kLimit);
  ASSERT_EQ(v.size(), 1u);
  EXPECT_EQ(v[0].verdict, GrindingCase::kLimitFound);
  ASSERT_TRUE(v[0].depth_mm);
  EXPECT_DOUBLE_EQ(*v[0].depth_mm, 0.2);
  EXPECT_TRUE(has(v[0].sentence, "250–350 km/h: grind welds whose short-wave bump δ2 exceeds 0.2 mm")) << v[0].sentence;
  EXPECT_TRUE(has(v[0].sentence, "182.4 kN at 350 km/h (limit 170 kN)")) << v[0].sentence;
  EXPECT_TRUE(has(v[0].sentence, "highest peak 159.0 kN, at 350 km/h")) << v[0].sentence;  // 120 + 35 + 4
  EXPECT_EQ(v[0].evidence.size(), 3u);
}

TEST(Grinding, AllDepthsQualify) {
  const auto v = grinding_verdicts(grid(), {{250, 350}}, kLimit);
  EXPECT_EQ(v[0].verdict, GrindingCase::kAllQualify);
  EXPECT_DOUBLE_EQ(*v[0].depth_mm, 0.3);
  EXPECT_TRUE(has(v[0].sentence, "every grid depth qualifies")) << v[0].sentence;
  EXPECT_TRUE(has(v[0].sentence, "beyond the grid")) << v[0].sentence;
}

TEST(Grinding, NoDepthQualifiesWhenContactIsLostAtTheSmallest) {
  auto t = grid();
  at(t, 300, 0.1) = run(300, 0.1, 130, true);
  const auto v = grinding_verdicts(t, {{250, 350}}, kLimit);
  EXPECT_EQ(v[0].verdict, GrindingCase::kNoneQualifies);
  EXPECT_FALSE(v[0].depth_mm);
  EXPECT_TRUE(has(v[0].sentence, "no grid depth qualifies")) << v[0].sentence;
  EXPECT_TRUE(has(v[0].sentence, "contact is lost at 300 km/h over 4.0 mm")) << v[0].sentence;
  EXPECT_TRUE(has(v[0].sentence, "below 0.1 mm")) << v[0].sentence;
}

TEST(Grinding, NoDepthQualifiesWhenEveryRunIsAboveTheLimit) {
  const auto v = grinding_verdicts(grid(200), {{250, 350}}, kLimit);
  EXPECT_EQ(v[0].verdict, GrindingCase::kNoneQualifies);
}

TEST(Grinding, ContactLossAtALargerDepthSetsTheLimit) {
  auto t = grid();
  at(t, 350, 0.2).contact_lost = true;  // force fine, contact lost
  const auto v = grinding_verdicts(t, {{250, 350}}, kLimit);
  EXPECT_EQ(v[0].verdict, GrindingCase::kLimitFound);
  EXPECT_DOUBLE_EQ(*v[0].depth_mm, 0.1);
}

TEST(Grinding, AForceAtTheLimitFails) {
  auto t = grid();
  at(t, 250, 0.2).max_kN = kLimit;  // "below the limit" is strict
  EXPECT_DOUBLE_EQ(*grinding_verdicts(t, {{250, 350}}, kLimit)[0].depth_mm, 0.1);
}

TEST(Grinding, ASmallerFailingDepthIsNotSkipped) {
  auto t = grid();
  at(t, 300, 0.2).max_kN = 175;  // 0.3 mm passes, but 0.2 mm does not: the answer stays 0.1 mm
  const auto v = grinding_verdicts(t, {{250, 350}}, kLimit);
  EXPECT_EQ(v[0].verdict, GrindingCase::kLimitFound);
  EXPECT_DOUBLE_EQ(*v[0].depth_mm, 0.1);
}

TEST(Grinding, IncompleteRunsMakeTheDataInsufficient) {
  auto t = grid();
  at(t, 300, 0.2) = run(300, 0.2, 0, false, "interrupted");
  auto v = grinding_verdicts(t, {{250, 350}}, kLimit);
  EXPECT_EQ(v[0].verdict, GrindingCase::kInsufficient);
  EXPECT_DOUBLE_EQ(*v[0].depth_mm, 0.1);
  EXPECT_TRUE(has(v[0].sentence, "insufficient data beyond δ2 = 0.1 mm")) << v[0].sentence;
  EXPECT_TRUE(has(v[0].sentence, "not known: V300_D0.2 (interrupted)")) << v[0].sentence;

  at(t, 250, 0.1) = run(250, 0.1, 0, false, "missing");
  v = grinding_verdicts(t, {{250, 350}}, kLimit);
  EXPECT_EQ(v[0].verdict, GrindingCase::kInsufficient);
  EXPECT_FALSE(v[0].depth_mm);
  EXPECT_TRUE(has(v[0].sentence, "insufficient data: at the smallest grid depth")) << v[0].sentence;
}

TEST(Grinding, AFailureOutweighsAnUnknownRunOfTheSameDepth) {
  auto t = grid();
  at(t, 250, 0.1) = run(250, 0.1, 0, false, "failed");
  at(t, 300, 0.1).max_kN = 190;
  EXPECT_EQ(grinding_verdicts(t, {{250, 350}}, kLimit)[0].verdict, GrindingCase::kNoneQualifies);
}

TEST(Grinding, BandWithoutRunsAndSharedEdges) {
  auto t = grid();
  at(t, 250, 0.3).max_kN = 171;  // 250 km/h belongs to both default bands
  const auto v = grinding_verdicts(t, kBands, kLimit);
  ASSERT_EQ(v.size(), 2u);
  EXPECT_DOUBLE_EQ(*v[0].depth_mm, 0.2);  // 200-250: only the 250 km/h runs
  EXPECT_DOUBLE_EQ(*v[1].depth_mm, 0.2);
  const auto none = grinding_verdicts(t, {{400, 450}}, kLimit);
  EXPECT_EQ(none[0].verdict, GrindingCase::kInsufficient);
  EXPECT_TRUE(has(none[0].sentence, "400–450 km/h: no recommendation: the sweep has no run in this speed band"));
}

}  // namespace
}  // namespace rw::sweep
