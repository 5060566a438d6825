#include "cases/output/history_csv.hpp"

#include "cases/pictures/run_layout.hpp"

#include <cstdio>

namespace rw::output {

std::string history_csv(std::span<const HistoryRow> rows) {
  std::string s = std::string(pictures::kHistoryTime) + "," + pictures::kHistoryPosition + "," +
                  pictures::kHistoryVerticalForce +
                  ",Fx_N,Fy_N,contact_area_m2,axle_dz_m,load_dz_m,dt_s,E_kinetic_J,E_internal_J,E_plastic_J,"
                  "E_hourglass_J,E_bulk_viscosity_J,E_spring_J,E_damping_J,E_contact_J,E_friction_J,W_external_J,"
                  "energy_residual,von_mises_max_Pa\n";
  char buf[64];
  for (const HistoryRow& r : rows) {
    const double v[] = {r.t_s,      r.x_m,          r.fz_N,      r.fx_N,    r.fy_N,     r.area_m2,   r.axle_dz_m,
                        r.load_dz_m, r.dt_s,        r.kinetic,   r.internal, r.plastic, r.hourglass, r.bulk_viscosity,
                        r.spring,   r.damping,      r.contact,   r.friction, r.external_work, r.balance, r.vm_max_Pa};
    for (std::size_t i = 0; i < std::size(v); ++i) {
      std::snprintf(buf, sizeof buf, "%.17g", v[i]);
      s += buf;
      s += i + 1 < std::size(v) ? ',' : '\n';
    }
  }
  return s;
}

}  // namespace rw::output
