#include "cases/resources/case_resources.hpp"

namespace rw {

OutputPlan outputPlan(const CaseConfig& c) {
  OutputPlan p;
  p.rolling = c.run.mode == RunMode::kRolling;
  p.distance_m = c.run.end_x_m - c.run.start_x_m;
  p.history_interval_m = c.run.history_interval_m;
  p.field_interval_m = c.run.field_interval_m;
  p.fields = c.output.fields, p.images = c.output.images, p.animation = c.output.animation;
  p.image_width_px = c.output.image_width_px, p.image_height_px = c.output.image_height_px;
  return p;
}

std::string checkCaseResources(const ModelCounts& counts, const CaseConfig& c, const std::filesystem::path& out_dir,
                               ResourceEstimate* estimate) {
  const ResourceEstimate e = estimateResources(counts, outputPlan(c));
  if (estimate != nullptr) *estimate = e;
  return checkResources(e, resolveLimits(c.limits.memory_limit_GiB, c.limits.disk_limit_GiB, out_dir));
}

}  // namespace rw
