#include "cases/config/sweep.hpp"

#include "cases/config/message_line.hpp"
#include "cases/config/schema.hpp"
#include "cases/config/suggest.hpp"
#include "cases/config/text_file.hpp"
#include "cases/config/toml_convert.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <set>

namespace rw {

namespace fs = std::filesystem;

namespace {

constexpr std::size_t kMaxAxisValues = 10000;
constexpr double kMaxRuns = 10000;  // a grid's product: more runs than anyone can afford, and expand_sweep's memory

std::string run_id_text(const std::string& literal_or_text) {
  std::string out;
  for (char c : literal_or_text) out += std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '-' || c == '_' ? c : '_';
  return out;
}

// Rounds a computed range value to 12 significant digits, so 0.1 + 2 x 0.1 is 0.3.
double tidy(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.12g", v);
  return std::strtod(buf, nullptr);
}

class SweepParser {
 public:
  explicit SweepParser(const fs::path& file) : label_(file.string()), dir_(file.parent_path()) { sweep_.file = file; }

  SweepLoad parse(std::string_view text) {
    toml::table root;
    try {
      root = toml::parse(text, label_);
    } catch (const toml::parse_error& e) {
      errors_.push_back({static_cast<int>(e.source().begin.line),
                         label_ + ":" + std::to_string(e.source().begin.line) + ": TOML syntax error at column " +
                             std::to_string(e.source().begin.column) + ": " + std::string(e.description())});
      return finish();
    }
    for (const auto& [key, node] : root) {
      const std::string name(key.str());
      const int line = key_line(key);
      const toml::table* t = node.as_table();
      if (!t) {
        error(line, name, "got " + describe_node(node) + " (expected a table: [sweep], [set], [grid], [fit] or [grinding])");
      } else if (name == "sweep") {
        read_sweep(*t);
      } else if (name == "set") {
        read_cases_keys(*t, "", "set");
      } else if (name == "grid") {
        read_cases_keys(*t, "", "grid");
      } else if (name == "fit") {
        read_fit(*t);
      } else if (name == "grinding") {
        read_grinding(*t);
      } else {
        const std::string near = closest_match(name, {"sweep", "set", "grid", "fit", "grinding"});
        error(line, name,
              "unknown section" + (near.empty() ? " (expected [sweep], [set], [grid], [fit] or [grinding])"
                                                : " (did you mean [" + near + "]?)"));
      }
    }
    for (auto axis = axes_.begin(); axis != axes_.end();) {
      const auto same_key = [&](const auto& o) { return o.second.key == axis->second.key; };
      if (std::none_of(fixed_.begin(), fixed_.end(), same_key)) {
        ++axis;
        continue;
      }
      error(axis->first, "grid." + axis->second.key, "also given in [set] (expected each key in [set] or [grid], not both)");
      grid_had_errors_ = true;
      axis = axes_.erase(axis);
    }
    if (sweep_.base_case.empty() && !has_key_error("sweep.base_case"))
      errors_.push_back({0, label_ + ": sweep.base_case: missing (expected base_case = \"CASE.toml\" in [sweep], "
                                     "relative to the sweep file)"});
    if (axes_.empty() && !grid_had_errors_)
      errors_.push_back({0, label_ + ": grid: empty grid (expected at least one \"section.key\" = [values] in [grid])"});
    double runs = 1;
    std::string sizes;
    for (const auto& [line, axis] : axes_) {
      runs *= static_cast<double>(axis.values.size());
      sizes += (sizes.empty() ? "" : " x ") + std::to_string(axis.values.size());
    }
    if (runs > kMaxRuns)
      errors_.push_back({0, label_ + ": grid: " + sizes + " = " + shortest_number(runs) + " runs (expected at most " +
                                std::to_string(static_cast<int>(kMaxRuns)) + " runs in a sweep)"});
    return finish();
  }

 private:
  struct Error {
    int line;
    std::string text;
  };

  void error(int line, const std::string& key, const std::string& message) {
    errors_.push_back({line, label_ + ":" + std::to_string(line) + ": " + key + ": " + message});
    error_keys_.insert(key);
  }
  bool has_key_error(const std::string& key) const { return error_keys_.count(key) > 0; }

  std::string origin(int line) const { return label_ + ":" + std::to_string(line); }

  // Reports the keys of a settings table that sweep_file_keys() does not list.
  void check_known(const toml::table& t, const std::string& section) {
    std::vector<std::string> known;
    for (const std::string& k : sweep_file_keys())
      if (k.compare(0, section.size() + 1, section + ".") == 0) known.push_back(k.substr(section.size() + 1));
    for (const auto& [key, node] : t) {
      const std::string name(key.str());
      if (std::find(known.begin(), known.end(), name) != known.end()) continue;
      const std::string near = closest_match(name, known);
      std::string all;
      for (const std::string& k : known) all += (all.empty() ? "" : ", ") + k;
      error(key_line(key), section + "." + name,
            "unknown key" + (near.empty() ? " (expected one of the [" + section + "] keys: " + all + ")"
                                          : " (did you mean " + section + "." + near + "?)"));
    }
  }

  // A number > 0 from a settings table.
  void read_positive(const toml::table& t, const std::string& section, const char* leaf, double& dst) {
    const auto it = t.find(leaf);
    if (it == t.end()) return;
    const std::string key = section + "." + leaf;
    const toml::node& n = it->second;
    const bool is_number = n.is_integer() || n.is_floating_point();
    const double v = is_number ? n.value<double>().value_or(0) : 0;
    if (!is_number || !std::isfinite(v) || v <= 0)
      error(key_line(it->first), key, "got " + describe_node(n) + " (expected a number > 0)");
    else
      dst = v;
  }

  void read_sweep(const toml::table& t) {
    check_known(t, "sweep");
    const auto it = t.find("base_case");
    if (it == t.end()) return;
    const toml::node& n = it->second;
    if (!n.is_string() || n.as_string()->get().empty()) {
      error(key_line(it->first), "sweep.base_case", "got " + describe_node(n) + " (expected the path of a case file)");
      return;
    }
    const fs::path given = n.as_string()->get();
    sweep_.base_case = (given.is_absolute() ? given : dir_ / given).lexically_normal();
  }

  void read_fit(const toml::table& t) {
    check_known(t, "fit");
    read_positive(t, "fit", "min_speed_kmh", sweep_.fit_min_speed_kmh);
  }

  void read_grinding(const toml::table& t) {
    check_known(t, "grinding");
    read_positive(t, "grinding", "force_limit_kN", sweep_.force_limit_kN);
    const auto it = t.find("bands_kmh");
    if (it == t.end()) return;
    const int line = key_line(it->first);
    const std::string expected = " (expected [[from_kmh, to_kmh], ...] with 0 < from_kmh < to_kmh)";
    const toml::array* rows = it->second.as_array();
    if (!rows || rows->empty()) {
      error(line, "grinding.bands_kmh", "got " + describe_node(it->second) + (rows ? " that is empty" : "") + expected);
      return;
    }
    std::vector<GrindingBand> bands;
    for (std::size_t i = 0; i < rows->size(); ++i) {
      const toml::array* row = (*rows)[i].as_array();
      const bool pair = row && row->size() == 2 && (*row)[0].is_number() && (*row)[1].is_number();
      const double lo = pair ? (*row)[0].value<double>().value_or(0) : 0;
      const double hi = pair ? (*row)[1].value<double>().value_or(0) : 0;
      if (!pair || !(lo > 0) || !(hi > lo)) {
        error(line, "grinding.bands_kmh", "band " + std::to_string(i + 1) + " is not a speed band" + expected);
        return;
      }
      bands.push_back({lo, hi});
    }
    sweep_.grinding_bands_kmh = bands;
  }

  // [set] and [grid]: case keys, quoted ("run.speed_kmh" = ...) or as nested tables.
  void read_cases_keys(const toml::table& t, const std::string& prefix, const std::string& section) {
    for (const auto& [key, node] : t) {
      const std::string name = prefix.empty() ? std::string(key.str()) : prefix + "." + std::string(key.str());
      const int line = key_line(key);
      if (const KeySpec* spec = find_case_key(name)) {
        if (section == "set")
          read_fixed(*spec, node, line);
        else
          read_axis(*spec, node, line);
      } else if (node.is_table() && is_case_table(name)) {
        read_cases_keys(*node.as_table(), name, section);
      } else {
        error(line, section + "." + name, unknown_key_message(name));
        if (section == "grid") grid_had_errors_ = true;
      }
    }
  }

  // Converts and checks one value of a case key; "" on success.
  std::string value_of(const KeySpec& spec, const toml::node& node, KeyValue& v) const {
    std::string problem = node_to_value(spec, node, v);
    if (problem.empty()) problem = check_value(spec, v);
    return problem;
  }

  void read_fixed(const KeySpec& spec, const toml::node& node, int line) {
    KeyValue v;
    if (const std::string problem = value_of(spec, node, v); !problem.empty()) {
      error(line, "set." + spec.name, problem);
      return;
    }
    fixed_.push_back({line, {spec.name, format_value(v, ValueStyle::kToml), origin(line), dir_}});
  }

  void add_axis_value(SweepAxis& axis, const KeyValue& v) {
    axis.values.push_back(format_value(v, ValueStyle::kToml));
    if (const double* d = std::get_if<double>(&v))
      axis.labels.push_back(shortest_number(*d));
    else if (const std::string* s = std::get_if<std::string>(&v))
      axis.labels.push_back(run_id_text(*s));
    else
      axis.labels.push_back(run_id_text(format_value(v, ValueStyle::kText)));
  }

  void read_axis(const KeySpec& spec, const toml::node& node, int line) {
    const std::string key = "grid." + spec.name;
    SweepAxis axis{spec.name, {}, {}, origin(line)};
    bool ok = true;
    if (const toml::array* list = node.as_array()) {
      if (list->empty()) {
        error(line, key, "empty list (expected at least one value: " + expected_text(spec) + ")");
        ok = false;
      }
      for (std::size_t i = 0; ok && i < list->size(); ++i) {
        KeyValue v;
        if (const std::string problem = value_of(spec, (*list)[i], v); !problem.empty()) {
          error(line, key, "value " + std::to_string(i + 1) + ": " + problem);
          ok = false;
        } else {
          add_axis_value(axis, v);
        }
      }
    } else if (const toml::table* range = node.as_table()) {
      ok = read_range(spec, *range, line, axis);
    } else {
      error(line, key, "got " + describe_node(node) +
                           " (expected a list [a, b, ...] or a range { from = a, to = b, step = s }; a single value "
                           "belongs in [set])");
      ok = false;
    }
    std::set<std::string> seen;
    for (std::size_t i = 0; ok && i < axis.values.size(); ++i)
      if (!seen.insert(axis.values[i]).second) {
        error(line, key, "the value " + axis.values[i] + " is listed twice (expected distinct values)");
        ok = false;
      }
    if (ok)
      axes_.push_back({line, std::move(axis)});
    else
      grid_had_errors_ = true;
  }

  bool read_range(const KeySpec& spec, const toml::table& t, int line, SweepAxis& axis) {
    const std::string key = "grid." + spec.name;
    if (spec.kind != KeyKind::kNumber && spec.kind != KeyKind::kInteger) {
      error(line, key, "a range for a key that is not a number (expected a list of " + expected_text(spec) + ")");
      return false;
    }
    bool ok = true;
    for (const auto& [k, n] : t) {
      const std::string name(k.str());
      if (name == "from" || name == "to" || name == "step") continue;
      const std::string near = closest_match(name, {"from", "to", "step"});
      error(key_line(k), key, "unknown range key " + name +
                                  (near.empty() ? "" : " (did you mean " + near + "?)") +
                                  " (expected { from = a, to = b, step = s })");
      ok = false;
    }
    if (!ok) return false;
    double bounds[3] = {0, 0, 0};
    const char* names[3] = {"from", "to", "step"};
    for (int i = 0; i < 3; ++i) {
      const toml::node* n = t.get(names[i]);
      if (!n || !(n->is_integer() || n->is_floating_point())) {
        error(line, key, std::string("range ") + names[i] + (n ? " is " + describe_node(*n) : " is missing") +
                             " (expected { from = a, to = b, step = s } with numbers)");
        return false;
      }
      bounds[i] = n->value<double>().value_or(0);
    }
    const double from = bounds[0], to = bounds[1], step = bounds[2];
    if (!(step > 0) || !(to >= from)) {
      error(line, key, "range from " + shortest_number(from) + " to " + shortest_number(to) + " step " +
                           shortest_number(step) + " (expected step > 0 and to >= from)");
      return false;
    }
    const double count = (to - from) / step;
    const double whole = std::round(count);
    if (std::abs(count - whole) > 1e-9 * std::max(1.0, whole) || whole + 1 > kMaxAxisValues) {
      error(line, key, "range from " + shortest_number(from) + " to " + shortest_number(to) + " step " +
                           shortest_number(step) + " does not land on `to` (expected to - from = a whole number " +
                           "of steps, at most " + std::to_string(kMaxAxisValues) + " values)");
      return false;
    }
    for (int i = 0; i <= static_cast<int>(whole); ++i) {
      const double x = tidy(from + i * step);
      KeyValue v = x;
      if (spec.kind == KeyKind::kInteger) {
        if (x != std::floor(x)) {
          error(line, key, "range value " + shortest_number(x) + " is not an integer (expected " + expected_text(spec) + ")");
          return false;
        }
        v = static_cast<std::int64_t>(x);
      }
      if (const std::string problem = check_value(spec, v); !problem.empty()) {
        error(line, key, "range value " + problem);
        return false;
      }
      add_axis_value(axis, v);
    }
    return true;
  }

  SweepLoad finish() {
    // toml++ iterates a table in key order: put [set] and [grid] back in file order.
    const auto by_line = [](const auto& a, const auto& b) { return a.first < b.first; };
    std::stable_sort(fixed_.begin(), fixed_.end(), by_line);
    std::stable_sort(axes_.begin(), axes_.end(), by_line);
    for (auto& [line, o] : fixed_) sweep_.fixed.push_back(std::move(o));
    for (auto& [line, a] : axes_) sweep_.axes.push_back(std::move(a));
    std::stable_sort(errors_.begin(), errors_.end(), [](const Error& a, const Error& b) { return a.line < b.line; });
    SweepLoad r;
    for (const Error& e : errors_) r.errors.push_back(message_line(e.text));
    r.sweep = std::move(sweep_);
    return r;
  }

  std::string label_;
  fs::path dir_;
  SweepConfig sweep_;
  std::vector<Error> errors_;
  std::vector<std::pair<int, Override>> fixed_;  // (line, override) until finish()
  std::vector<std::pair<int, SweepAxis>> axes_;  // (line, axis) until finish()
  std::set<std::string> error_keys_;
  bool grid_had_errors_ = false;
};

}  // namespace

const std::vector<std::string>& sweep_file_keys() {
  static const std::vector<std::string> keys = {"sweep.base_case", "fit.min_speed_kmh", "grinding.bands_kmh",
                                                "grinding.force_limit_kN"};
  return keys;
}

SweepLoad load_sweep(const fs::path& file) {
  std::string text, why;
  if (!read_text_file(file, text, why)) {
    SweepLoad failed;
    failed.errors.push_back(message_line(file.string() + ": cannot read the sweep file: " + why + " (expected a readable TOML file)"));
    return failed;
  }
  return load_sweep_text(text, file);
}

SweepLoad load_sweep_text(std::string_view toml, const fs::path& file) { return SweepParser(file).parse(toml); }

std::vector<SweepRun> expand_sweep(const SweepConfig& sweep) {
  std::vector<SweepRun> runs;
  if (sweep.axes.empty()) return runs;
  // An axis is named by its leaf ("speed_kmh") unless two axes share that leaf.
  std::vector<std::string> names;
  for (const SweepAxis& a : sweep.axes) {
    const std::string leaf = a.key.substr(a.key.rfind('.') + 1);
    const bool shared = std::count_if(sweep.axes.begin(), sweep.axes.end(), [&](const SweepAxis& b) {
                          return b.key.substr(b.key.rfind('.') + 1) == leaf;
                        }) > 1;
    names.push_back(shared ? a.key : leaf);
  }
  std::vector<std::size_t> index(sweep.axes.size(), 0);
  for (;;) {
    SweepRun run;
    run.overrides = sweep.fixed;
    for (std::size_t a = 0; a < sweep.axes.size(); ++a) {
      const SweepAxis& axis = sweep.axes[a];
      run.id += (a ? "__" : "") + names[a] + "=" + axis.labels[index[a]];
      run.overrides.push_back({axis.key, axis.values[index[a]], axis.origin, sweep.file.parent_path()});
    }
    runs.push_back(std::move(run));
    // Odometer step: the last axis varies fastest.
    std::size_t a = sweep.axes.size();
    while (a > 0) {
      --a;
      if (++index[a] < sweep.axes[a].values.size()) break;
      index[a] = 0;
      if (a == 0) return runs;
    }
  }
}

std::vector<std::string> check_sweep_runs(const SweepConfig& sweep, const std::vector<SweepRun>& runs,
                                          std::vector<std::string>* notes) {
  const CaseLoad base = load_case(sweep.base_case, sweep.fixed);
  if (!base.ok()) return base.errors;
  std::vector<std::string> errors;
  for (const SweepRun& run : runs) {
    const CaseLoad l = load_case(sweep.base_case, run.overrides);
    for (const std::string& e : l.errors) errors.push_back(e + " (run " + run.id + ")");
    if (notes)
      for (const std::string& n : l.notes) notes->push_back(n + " (run " + run.id + ")");
  }
  return errors;
}

}  // namespace rw
