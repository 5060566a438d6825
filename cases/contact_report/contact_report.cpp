#include "cases/contact_report/contact_report.hpp"

#include <cmath>
#include <cstdio>
#include <sstream>

namespace rw {

namespace {

std::string num(double v) {
  if (!std::isfinite(v)) return "null";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

void figures_json(std::ostringstream& o, const char* name, const ContactFigures& f, const std::string& pad) {
  o << pad << '"' << name << "\": {\"force_kN\": " << num(f.force_kN) << ", \"a_mm\": " << num(f.a_mm)
    << ", \"b_mm\": " << num(f.b_mm) << ", \"p0_MPa\": " << num(f.p0_MPa) << ", \"vm_max_MPa\": " << num(f.vm_max_MPa)
    << ", \"vm_depth_mm\": " << num(f.vm_depth_mm)
    << ", \"wheel_transverse_radius_mm\": " << num(f.wheel_transverse_radius_mm)
    << ", \"rail_crown_radius_mm\": " << num(f.rail_crown_radius_mm) << '}';
}

}  // namespace

ContactReport contact_report(const TrackModel& tm, const CaseConfig& c) {
  ContactReport r;
  r.patch = measure_contact_patch(tm);
  r.radii = contact_radii(c, tm);
  r.reference = hertz_reference(c, r.radii, r.patch.force);
  const double rt = r.radii.wheel_transverse * 1e3, rc = r.radii.rail_crown * 1e3;
  r.contact = {r.patch.force * 1e-3, r.patch.a * 1e3, r.patch.b * 1e3, r.patch.p_max * 1e-6,
               r.patch.vm_max * 1e-6, r.patch.vm_depth * 1e3, rt, rc};
  const HertzContact& h = r.reference.contact;
  r.hertz = {h.load * 1e-3, h.semi_axis_x * 1e3, h.semi_axis_y * 1e3, h.p0 * 1e-6,
             r.reference.von_mises.von_mises * 1e-6, r.reference.von_mises.depth * 1e3, rt, rc};
  return r;
}

std::string contact_report_json(const ContactReport& r, int indent) {
  const std::string pad(static_cast<std::size_t>(indent), ' ');
  std::ostringstream o;
  figures_json(o, "contact", r.contact, pad);
  o << ",\n";
  figures_json(o, "hertz", r.hertz, pad);
  return o.str();
}

}  // namespace rw
