#include "cases/sweep/run_results.hpp"

#include "cases/pictures/json_reader.hpp"
#include "cases/sweep/json_text.hpp"

#include <cstdio>
#include <system_error>

namespace rw::sweep {

namespace fs = std::filesystem;
using pictures::JsonValue;

namespace {

std::optional<double> number_at(const JsonValue& root, std::string_view path) {
  const JsonValue* v = root.at_path(path);
  if (!v || !v->number()) return std::nullopt;
  return *v->number();
}

std::string string_at(const JsonValue& root, std::string_view path) {
  const JsonValue* v = root.at_path(path);
  const std::string* s = v ? std::get_if<std::string>(&v->v) : nullptr;
  return s ? *s : std::string();
}

std::optional<bool> bool_at(const JsonValue& root, std::string_view path) {
  const JsonValue* v = root.at_path(path);
  const bool* b = v ? std::get_if<bool>(&v->v) : nullptr;
  if (!b) return std::nullopt;
  return *b;
}

StressPeak stress_at(const JsonValue& root, const std::string& prefix, const char* value_key) {
  return {number_at(root, prefix + "." + value_key), string_at(root, prefix + ".body"), number_at(root, prefix + ".x_m"),
          number_at(root, prefix + ".depth_mm")};
}

std::string csv_field(const std::optional<double>& v) {
  if (!v) return "";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", *v);
  return buf;
}

// Quotes a text field when it holds a comma, quote or line break (RFC 4180).
std::string csv_text(const std::string& s) {
  if (s.find_first_of(",\"\n\r") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

}  // namespace

RunResult read_run_result(const std::string& id, const fs::path& summary_file, double speed_kmh, double weld_depth_mm) {
  RunResult r;
  r.id = id;
  r.speed_kmh = speed_kmh;
  r.weld_depth_mm = weld_depth_mm;
  std::error_code ec;
  if (!fs::exists(summary_file, ec)) {
    r.failure = summary_file.string() + ": no summary (the run did not finish)";
    return r;
  }
  JsonValue root;
  try {
    root = pictures::read_json_file(summary_file);
  } catch (const std::exception& e) {
    r.status = "unreadable";
    r.failure = e.what();
    return r;
  }
  r.status = string_at(root, "status");
  if (r.status.empty()) r.status = "unreadable";
  if (!r.complete()) {
    const std::string why = string_at(root, "failure");
    r.failure = summary_file.string() + ": status " + r.status + (why.empty() ? "" : ": " + why);
    return r;
  }
  r.speed_kmh = number_at(root, "speed_kmh").value_or(speed_kmh);
  r.weld_depth_mm = number_at(root, "weld_depth_mm").value_or(weld_depth_mm);
  r.static_load_kN = number_at(root, "static_wheel_load_kN");
  r.P1_kN = number_at(root, "P1_kN");
  r.P1_x_m = number_at(root, "P1_x_m");
  r.P2_kN = number_at(root, "P2_kN");
  r.P2_x_m = number_at(root, "P2_x_m");
  r.max_kN = number_at(root, "force.max_kN");
  r.max_x_m = number_at(root, "force.max_x_m");
  r.min_kN = number_at(root, "force.min_kN");
  r.min_x_m = number_at(root, "force.min_x_m");
  r.contact_lost = bool_at(root, "contact_loss.lost");
  r.contact_loss_length_m = number_at(root, "contact_loss.length_m");
  r.contact_loss_first_x_m = number_at(root, "contact_loss.first_x_m");
  for (int w = 0; w < 3; ++w) r.von_mises[w] = stress_at(root, std::string("von_mises.") + kStressWindows[w], "max_MPa");
  r.residual = stress_at(root, "residual", "max_von_mises_MPa");
  r.weld_plastic_strain_max = number_at(root, "weld_plastic_strain_max");
  r.wall_time_s = number_at(root, "run.wall_time_s");
  return r;
}

std::string sweep_csv(const std::vector<RunResult>& runs) {
  std::string s = "run_id,status,speed_kmh,weld_depth_mm,static_load_kN,P1_kN,P1_x_m,P2_kN,P2_x_m,Fmax_kN,Fmax_x_m,"
                  "Fmin_kN,Fmin_x_m,contact_lost,contact_loss_length_m,contact_loss_first_x_m";
  for (const char* w : kStressWindows)
    for (const char* part : {"_MPa", "_body", "_x_m", "_depth_mm"}) {
      s += ",vm_";
      s += w;
      s += part;
    }
  s += ",residual_vm_MPa,residual_body,residual_x_m,residual_depth_mm,weld_plastic_strain_max,wall_time_s\n";
  // Appends one field; a comma before all but the first of a row.
  bool first = true;
  const auto add = [&](const std::string& field) {
    if (!first) s += ',';
    s += field;
    first = false;
  };
  const auto add_stress = [&](const StressPeak& p) {
    add(csv_field(p.MPa));
    add(csv_text(p.body));
    add(csv_field(p.x_m));
    add(csv_field(p.depth_mm));
  };
  for (const RunResult& r : runs) {
    first = true;
    add(csv_text(r.id));
    add(r.status);
    for (const auto& v : {std::optional<double>(r.speed_kmh), std::optional<double>(r.weld_depth_mm), r.static_load_kN,
                          r.P1_kN, r.P1_x_m, r.P2_kN, r.P2_x_m, r.max_kN, r.max_x_m, r.min_kN, r.min_x_m})
      add(csv_field(v));
    add(r.contact_lost ? (*r.contact_lost ? "yes" : "no") : "");
    add(csv_field(r.contact_loss_length_m));
    add(csv_field(r.contact_loss_first_x_m));
    for (const StressPeak& p : r.von_mises) add_stress(p);
    add_stress(r.residual);
    add(csv_field(r.weld_plastic_strain_max));
    add(csv_field(r.wall_time_s));
    s += '\n';
  }
  return s;
}

}  // namespace rw::sweep
