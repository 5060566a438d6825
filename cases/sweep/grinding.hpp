// The grinding rule of the sweep: for each speed band [from, to] km/h (both
// ends included), the largest weld depth delta2 of the grid such that at it
// AND at every smaller grid depth, every run of the band completed, kept
// wheel/rail contact and stayed below the force limit (force.max_kN <
// limit). The verdict says which case applies, as a sentence an engineer can
// act on, with the runs behind it. Inputs borrowed; results owned.
#pragma once

#include "cases/config/sweep.hpp"
#include "cases/sweep/run_results.hpp"

#include <optional>
#include <string>
#include <vector>

namespace rw::sweep {

enum class GrindingCase {
  kLimitFound,      // depths up to depth_mm qualify, the next grid depth fails
  kAllQualify,      // every grid depth qualifies: the limit lies beyond the grid
  kNoneQualifies,   // the smallest grid depth already fails
  kInsufficient,    // no run in the band, or a needed run did not complete
};

struct GrindingVerdict {
  GrindingBand band;
  GrindingCase verdict = GrindingCase::kInsufficient;
  std::optional<double> depth_mm;     // the largest qualifying grid depth
  std::string sentence;               // the recommendation, one paragraph
  std::vector<std::string> evidence;  // one line per grid depth of the band
};

std::vector<GrindingVerdict> grinding_verdicts(const std::vector<RunResult>& runs,
                                               const std::vector<GrindingBand>& bands, double force_limit_kN);

}  // namespace rw::sweep
