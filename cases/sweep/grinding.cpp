#include "cases/sweep/grinding.hpp"

#include <cstdio>
#include <set>

namespace rw::sweep {

namespace {

std::string fmt(const char* f, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, f, v);
  return buf;
}

std::string band_text(const GrindingBand& b) {
  return fmt("%g", b.from_kmh) + "–" + fmt("%g", b.to_kmh) + " km/h";
}

std::string depth_text(double d) { return "δ2 = " + fmt("%g", d) + " mm"; }

enum class DepthState { kPass, kFail, kUnknown };

struct DepthCheck {
  double depth_mm = 0;
  DepthState state = DepthState::kPass;
  std::string why;                    // failures, or the runs not known
  double peak_kN = 0, peak_speed = 0; // highest force.max of the depth's runs
  std::string speeds;                 // "250, 300, 350"
};

DepthCheck check_depth(const std::vector<const RunResult*>& runs, double depth, double limit) {
  DepthCheck c;
  c.depth_mm = depth;
  std::string fails, unknown;
  for (const RunResult* r : runs) {
    c.speeds += (c.speeds.empty() ? "" : ", ") + fmt("%g", r->speed_kmh);
    if (!r->complete() || !r->max_kN || !r->contact_lost) {
      unknown += (unknown.empty() ? "" : "; ") + r->id + " (" + (r->complete() ? "no force figures" : r->status) + ")";
      continue;
    }
    if (*r->max_kN > c.peak_kN || c.peak_speed == 0) {
      c.peak_kN = *r->max_kN;
      c.peak_speed = r->speed_kmh;
    }
    if (*r->contact_lost)
      fails += (fails.empty() ? "" : "; ") + std::string("contact is lost at ") + fmt("%g", r->speed_kmh) + " km/h" +
               (r->contact_loss_length_m ? " over " + fmt("%.1f", *r->contact_loss_length_m * 1e3) + " mm" : "");
    if (*r->max_kN >= limit)
      fails += (fails.empty() ? "" : "; ") + std::string("the peak force reaches ") + fmt("%.1f", *r->max_kN) +
               " kN at " + fmt("%g", r->speed_kmh) + " km/h (limit " + fmt("%g", limit) + " kN)";
  }
  if (!fails.empty()) {
    c.state = DepthState::kFail;
    c.why = fails;
  } else if (!unknown.empty()) {
    c.state = DepthState::kUnknown;
    c.why = "not known: " + unknown;
  }
  return c;
}

std::string evidence_line(const DepthCheck& c) {
  std::string s = depth_text(c.depth_mm) + " (runs at " + c.speeds + " km/h): ";
  switch (c.state) {
    case DepthState::kPass:
      return s + "contact kept, peak " + fmt("%.1f", c.peak_kN) + " kN at " + fmt("%g", c.peak_speed) + " km/h";
    case DepthState::kFail: return s + "fails: " + c.why;
    case DepthState::kUnknown: return s + c.why;
  }
  return s;
}

}  // namespace

std::vector<GrindingVerdict> grinding_verdicts(const std::vector<RunResult>& runs,
                                               const std::vector<GrindingBand>& bands, double limit) {
  std::vector<GrindingVerdict> out;
  for (const GrindingBand& band : bands) {
    GrindingVerdict v;
    v.band = band;
    const std::string name = band_text(band);
    std::set<double> depths;
    for (const RunResult& r : runs)
      if (r.speed_kmh >= band.from_kmh && r.speed_kmh <= band.to_kmh) depths.insert(r.weld_depth_mm);
    if (depths.empty()) {
      v.sentence = name + ": no recommendation: the sweep has no run in this speed band.";
      out.push_back(std::move(v));
      continue;
    }
    std::vector<DepthCheck> checks;
    for (double d : depths) {
      std::vector<const RunResult*> at;
      for (const RunResult& r : runs)
        if (r.weld_depth_mm == d && r.speed_kmh >= band.from_kmh && r.speed_kmh <= band.to_kmh) at.push_back(&r);
      checks.push_back(check_depth(at, d, limit));
      v.evidence.push_back(evidence_line(checks.back()));
    }
    std::size_t pass = 0;
    while (pass < checks.size() && checks[pass].state == DepthState::kPass) ++pass;
    const std::string criterion = "the wheel keeps contact and the peak force stays below " + fmt("%g", limit) + " kN";
    if (pass == 0 && checks[0].state == DepthState::kUnknown) {
      v.sentence = name + ": insufficient data: at the smallest grid depth " + depth_text(checks[0].depth_mm) + ", " +
                   checks[0].why + ". Complete these runs (re-run the sweep) before deciding.";
    } else if (pass == 0) {
      v.verdict = GrindingCase::kNoneQualifies;
      v.sentence = name + ": no grid depth qualifies: already at the smallest grid depth " +
                   depth_text(checks[0].depth_mm) + ", " + checks[0].why + ". Grind every weld of this band to below " +
                   fmt("%g", checks[0].depth_mm) + " mm; this sweep does not show how far below (add smaller depths).";
    } else {
      const DepthCheck& ok = checks[pass - 1];
      v.depth_mm = ok.depth_mm;
      double peak = 0, at = 0;
      for (std::size_t i = 0; i < pass; ++i)
        if (checks[i].peak_kN > peak) {
          peak = checks[i].peak_kN;
          at = checks[i].peak_speed;
        }
      const std::string kept = "up to " + depth_text(ok.depth_mm) + " " + criterion + " (highest peak " +
                               fmt("%.1f", peak) + " kN, at " + fmt("%g", at) + " km/h)";
      if (pass == checks.size()) {
        v.verdict = GrindingCase::kAllQualify;
        v.sentence = name + ": every grid depth qualifies: " + kept + ". No weld up to " +
                     fmt("%g", ok.depth_mm) + " mm needs grinding on these criteria; the depth that would need it "
                     "lies beyond the grid (add larger depths to find it).";
      } else if (checks[pass].state == DepthState::kFail) {
        v.verdict = GrindingCase::kLimitFound;
        v.sentence = name + ": grind welds whose short-wave bump δ2 exceeds " + fmt("%g", ok.depth_mm) + " mm: " + kept +
                     "; at " + depth_text(checks[pass].depth_mm) + " " + checks[pass].why + ".";
      } else {
        v.verdict = GrindingCase::kInsufficient;
        v.sentence = name + ": insufficient data beyond " + depth_text(ok.depth_mm) + ": " + kept + "; at " +
                     depth_text(checks[pass].depth_mm) + " the result is " + checks[pass].why +
                     ". Until those runs complete, grind welds whose short-wave bump δ2 exceeds " + fmt("%g", ok.depth_mm) +
                     " mm.";
      }
    }
    out.push_back(std::move(v));
  }
  return out;
}

}  // namespace rw::sweep
