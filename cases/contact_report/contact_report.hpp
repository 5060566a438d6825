// The static contact report of a settled TrackModel (run.mode = "static"): the measured
// patch (contact_patch.hpp) beside the Hertz solution for the same normal force and the
// case's radii and elastic constants (hertz_reference.hpp), as the summary's `contact`
// and `hertz` objects. The run driver calls contact_report after settling and writes
// contact_report_json into summary.json.
#pragma once

#include "cases/assembly/track_model.hpp"
#include "cases/config/case_config.hpp"
#include "cases/contact_report/contact_patch.hpp"
#include "cases/contact_report/hertz_reference.hpp"

#include <string>

namespace rw {

// Summary figures in the summary's units. Radii: infinity for a flat profile (a cone),
// written as null in JSON.
struct ContactFigures {
  double force_kN = 0.0;    // normal force of the contact
  double a_mm = 0.0;        // semi-axis along the rail
  double b_mm = 0.0;        // semi-axis across (in the rail's inclined frame)
  double p0_MPa = 0.0;      // peak pressure
  double vm_max_MPa = 0.0;  // subsurface von Mises maximum in the rail
  double vm_depth_mm = 0.0; // its depth below the crown
  double wheel_transverse_radius_mm = 0.0;
  double rail_crown_radius_mm = 0.0;
};

struct ContactReport {
  ContactFigures contact, hertz;
  ContactPatch patch;
  ContactRadii radii;
  HertzReference reference;  // for patch.force
};

// Throws std::runtime_error when the patch is not resolved (contact_patch.hpp) and
// std::invalid_argument when Hertz does not apply to the geometry (hertz_reference.hpp).
ContactReport contact_report(const TrackModel& tm, const CaseConfig& c);

// `"contact": {...},` newline `"hertz": {...}` (two members of the summary object, no
// trailing comma), each line prefixed by `indent` spaces; numbers with 6 significant digits.
std::string contact_report_json(const ContactReport& r, int indent = 2);

}  // namespace rw
