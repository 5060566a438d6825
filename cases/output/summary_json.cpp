#include "cases/output/summary_json.hpp"

#include "cases/config/case_writer.hpp"

#include <algorithm>
#include <cstdio>

namespace rw::output {

namespace {

std::string num(double v) {
  char b[40];
  std::snprintf(b, sizeof b, "%.17g", v);
  return b;
}
std::string num(const std::optional<double>& v, double scale = 1.0) { return v ? num(*v * scale) : "null"; }

std::string str(const std::string& s) {
  std::string o = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') o += '\\', o += c;
    else if (static_cast<unsigned char>(c) < 0x20) o += ' ';
    else o += c;
  }
  return o + "\"";
}

std::string stress(const StressPeak& p) {
  if (!p.vm_Pa) return "{ \"max_MPa\": null, \"body\": null, \"x_m\": null, \"y_m\": null, \"depth_mm\": null }";
  return "{ \"max_MPa\": " + num(*p.vm_Pa * 1e-6) + ", \"body\": " + str(p.body) + ", \"x_m\": " + num(p.x_m) +
         ", \"y_m\": " + num(p.y_m) + ", \"depth_mm\": " + num(p.depth_m * 1e3) + " }";
}

}  // namespace

std::string summary_json(const RunState& s, const ForceFigures& f, const StressFigures& sf, const RunStatus& st) {
  const CaseConfig& c = s.config;
  const TrackModel& m = s.model;
  const std::int64_t elements = static_cast<std::int64_t>(m.mesh.element_count());
  double hourglass_ratio = 0.0;
  if (!s.history.empty()) {
    const HistoryRow& last = s.history.back();
    hourglass_ratio = last.internal != 0.0 ? last.hourglass / std::abs(last.internal) : 0.0;
  }
  const double weld_depth = c.weld.shape == WeldShape::kNone ? 0.0 : c.weld.short_wave_depth_mm;
  std::string j = "{\n";
  const auto key = [&](const std::string& k, const std::string& v, bool last = false) {
    j += "  \"" + k + "\": " + v + (last ? "\n" : ",\n");
  };
  key("format", str("railweld-summary-1"));
  key("railweld_version", str(RAILWELD_VERSION));
  key("case_name", str(c.case_info.name));
  key("case_hash", str(case_hash(c)));
  key("status", str(st.status));
  key("failure", st.failure.empty() ? "null" : str(st.failure));
  key("speed_kmh", num(c.run.speed_kmh));
  key("weld_depth_mm", num(weld_depth));
  key("static_wheel_load_kN", num(s.static_load_N * 1e-3));
  key("P1_kN", num(f.p1.force_N, 1e-3));
  key("P1_x_m", num(f.p1.x_m));
  key("P2_kN", num(f.p2.force_N, 1e-3));
  key("P2_x_m", num(f.p2.x_m));
  key("force", "{ \"max_kN\": " + num(f.max.force_N, 1e-3) + ", \"max_x_m\": " + num(f.max.x_m) +
                   ", \"min_kN\": " + num(f.min.force_N, 1e-3) + ", \"min_x_m\": " + num(f.min.x_m) +
                   ", \"mean_before_kN\": " + num(f.mean_before_N, 1e-3) + ", \"P1_kN\": " + num(f.p1.force_N, 1e-3) +
                   ", \"P1_x_m\": " + num(f.p1.x_m) + ", \"P2_kN\": " + num(f.p2.force_N, 1e-3) +
                   ", \"P2_x_m\": " + num(f.p2.x_m) + ", \"contact_lost\": " + (f.contact_lost ? "true" : "false") +
                   ", \"contact_lost_length_m\": " + num(f.contact_lost_length_m) + " }");
  key("contact_loss", std::string("{ \"lost\": ") + (f.contact_lost ? "true" : "false") +
                          ", \"length_m\": " + num(f.contact_lost_length_m) + ", \"first_x_m\": " + num(f.first_lost_x_m) + " }");
  key("von_mises", "{\n    \"before\": " + stress(sf.before) + ",\n    \"during\": " + stress(sf.during) +
                       ",\n    \"after\": " + stress(sf.after) + " }");
  key("residual", sf.residual.vm_Pa ? "{ \"max_von_mises_MPa\": " + num(*sf.residual.vm_Pa * 1e-6) + ", \"body\": " +
                                          str(sf.residual.body) + ", \"x_m\": " + num(sf.residual.x_m) +
                                          ", \"depth_mm\": " + num(sf.residual.depth_m * 1e3) + " }"
                                    : "{ \"max_von_mises_MPa\": null, \"body\": null, \"x_m\": null, \"depth_mm\": null }");
  key("residual_von_mises_rail_MPa", num(sf.residual.vm_Pa, 1e-6));
  key("weld_plastic_strain_max", num(sf.plastic_weld));
  key("plastic_strain_max", "{ \"weld\": " + num(sf.plastic_weld) + ", \"rail\": " + num(sf.plastic_rail) +
                                ", \"wheel\": " + num(sf.plastic_wheel) + " }");
  const SettleResult& se = s.settling;
  key("settling", std::string("{ \"converged\": ") + (se.converged ? "true" : "false") + ", \"steps\": " +
                      std::to_string(se.steps) + ", \"residual_ratio\": " + num(se.residual_ratio) +
                      ", \"kinetic_ratio\": " + num(se.kinetic_ratio) + ", \"wheel_load_kN\": " +
                      num(se.wheel_load_N * 1e-3) + ", \"dt_s\": " + num(se.dt_s) + " }");
  const double dt = s.history.empty() ? 0.0 : s.history.back().dt_s;
  const double updates = st.wall_time_s > 0 ? static_cast<double>(s.step) * static_cast<double>(elements) / st.wall_time_s : 0.0;
  key("run", "{ \"steps\": " + std::to_string(s.step) + ", \"dt_s\": " + num(dt) + ", \"wall_time_s\": " +
                 num(st.wall_time_s) + ", \"wall_s\": " + num(st.wall_time_s) + ", \"threads\": " +
                 std::to_string(st.threads) + ", \"elements\": " + std::to_string(elements) + ", \"nodes\": " +
                 std::to_string(m.mesh.node_count()) + ", \"element_updates_per_s\": " + num(updates) + " }");
  key("energy", "{ \"max_residual_ratio\": " + num(s.max_balance) + ", \"balance_error\": " + num(s.max_balance) +
                    ", \"hourglass_ratio\": " + num(hourglass_ratio) + " }");
  key("case", case_to_json(c, 2), true);
  return j + "}\n";
}

}  // namespace rw::output
