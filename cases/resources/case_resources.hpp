// A case's side of the resource check (resource_estimate.hpp): its output plan from
// the [run] and [output] keys, its limits from [limits], and the check the run driver
// calls once the mesh is built, before the solver allocates anything.
#pragma once

#include "cases/config/case_config.hpp"
#include "cases/resources/resource_estimate.hpp"

#include <filesystem>
#include <string>

namespace rw {

OutputPlan outputPlan(const CaseConfig& c);

// "" when the case fits, else the one-line refusal (exit code 2 in the driver). The
// estimate is returned through `estimate` when given (for the log or the summary).
std::string checkCaseResources(const ModelCounts& counts, const CaseConfig& c, const std::filesystem::path& out_dir,
                               ResourceEstimate* estimate = nullptr);

}  // namespace rw
