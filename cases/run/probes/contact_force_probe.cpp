#include "cases/run/probes/contact_force_probe.hpp"

namespace rw {

double wheel_vertical_force(const TrackModel& m) {
  const ContactOutput& o = m.contact->output();
  return o.normal_force[0][2] + o.tangential_force[0][2];
}

void probe_contact_force(const TrackModel& m, HistoryRow& row) {
  const ContactOutput& o = m.contact->output();
  const NodeState& n = m.domain->nodes;
  row.fz_N = wheel_vertical_force(m);
  row.fx_N = o.normal_force[0][0] + o.tangential_force[0][0];
  row.fy_N = o.normal_force[0][1] + o.tangential_force[0][1];
  row.area_m2 = o.area;
  row.axle_dz_m = n.z[m.hub_node] - n.z0[m.hub_node];
  row.load_dz_m = n.z[m.load_node] - n.z0[m.load_node];
}

}  // namespace rw
