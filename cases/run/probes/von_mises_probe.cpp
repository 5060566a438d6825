#include "cases/run/probes/von_mises_probe.hpp"

#include "cases/run/probes/element_stress.hpp"

#include <limits>

namespace rw {

void probe_von_mises(RunState& s, HistoryRow& row) {
  element_von_mises(s.model, s.element_vm);
  row.vm_max_Pa = -1.0;
  for (std::size_t e = 0; e < s.element_vm.size(); ++e) {
    const std::int32_t id = static_cast<std::int32_t>(e);
    if (is_steel_body(s.model, id) && s.element_vm[e] > row.vm_max_Pa) row.vm_max_Pa = s.element_vm[e], row.vm_element = id;
  }
  if (row.vm_element < 0) {  // every stress non-finite: the run's guard stops on the NaN
    row.vm_max_Pa = std::numeric_limits<double>::quiet_NaN();
    return;
  }
  const std::array<double, 3> c = element_centroid(s.model, row.vm_element);
  row.vm_x_m = c[0], row.vm_y_m = c[1];
}

}  // namespace rw
