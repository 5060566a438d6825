// A case's output plan and resource check: counts from the default case's keys
// (rolling -0.5 -> 1.2 m, fields every 0.05 m, history every 1 mm), a static case, and
// a memory limit refusing a model too big for it.
#include "cases/resources/case_resources.hpp"

#include <gtest/gtest.h>

namespace rw {
namespace {

TEST(CaseResources, OutputCountsFollowTheCase) {
  CaseConfig cfg;
  const ModelCounts m{1000, 800};
  ResourceEstimate e = estimateResources(m, outputPlan(cfg));
  EXPECT_EQ(e.field_frames, 36u);  // 1.7 / 0.05 = 34 intervals, 35 instants, + the end
  EXPECT_EQ(e.history_rows, 1702u);
  EXPECT_EQ(e.picture_files, 11u + (cfg.output.animation ? 38u : 0u));
  cfg.output.fields = false;
  e = estimateResources(m, outputPlan(cfg));
  EXPECT_EQ(e.fields, 0.0);
  EXPECT_EQ(e.images, 0.0);  // pictures are drawn from the field outputs
  cfg.run.mode = RunMode::kStatic;
  cfg.output.fields = true;
  EXPECT_EQ(estimateResources(m, outputPlan(cfg)).field_frames, 1u);
}

TEST(CaseResources, MemoryLimitRefusesAHugeModel) {
  CaseConfig cfg;
  cfg.limits.memory_limit_GiB = 0.5;
  const ModelCounts huge{3'000'000, 2'800'000, 4, 200'000, 200'000};
  ResourceEstimate e;
  const std::string why = checkCaseResources(huge, cfg, std::filesystem::temp_directory_path(), &e);
  EXPECT_GT(e.memory(), 0.5 * 1024 * 1024 * 1024);
  EXPECT_NE(why.find("limits.memory_limit_GiB = 0.5"), std::string::npos) << why;
  cfg.limits.memory_limit_GiB = 1e6;
  cfg.limits.disk_limit_GiB = 1e6;
  cfg.output.fields = false;
  EXPECT_EQ(checkCaseResources(ModelCounts{1000, 800}, cfg, std::filesystem::temp_directory_path()), "");
}

}  // namespace
}  // namespace rw
