#include "cases/config/schema.hpp"
#include "cases/config/sweep.hpp"
#include "cases/config/toml_convert.hpp"
#include "tests/fuzz/contract.hpp"
#include "tests/fuzz/fuzz_targets.hpp"

#include <set>

namespace rw::fuzz {

namespace {

// The loader reads an override value as the TOML `value = LITERAL`: an axis value
// must read back to the same literal, as the sweep checked it.
std::string check_literal(const std::string& key, const std::string& literal) {
  const KeySpec* spec = find_case_key(key);
  if (!spec) return "axis of an unknown key " + key;
  toml::table t;
  try {
    t = toml::parse("value = " + literal);
  } catch (const toml::parse_error& e) {
    return key + ": the axis value " + literal + " is not TOML: " + std::string(e.description());
  }
  const toml::node* node = t.get("value");
  KeyValue v;
  if (!node) return key + ": the axis value " + literal + " reads as nothing";
  if (std::string p = node_to_value(*spec, *node, v); !p.empty()) return key + ": the axis value " + literal + ": " + p;
  if (std::string p = check_value(*spec, v); !p.empty()) return key + ": the axis value " + literal + ": " + p;
  if (format_value(v, ValueStyle::kToml) != literal)
    return key + ": the axis value " + literal + " reads back as " + format_value(v, ValueStyle::kToml);
  return "";
}

}  // namespace

std::string sweep_toml(std::string_view input) {
  // Small sweeps also load every run (each a case file read): keeps executions fast.
  constexpr std::size_t kMaxRunsChecked = 8;
  const SweepLoad load = load_sweep_text(input, data_dir() / "fuzz_sweep.toml");
  if (std::string e = check_lines(load.errors, "errors"); !e.empty() || !load.ok()) return e;
  const SweepConfig& s = load.sweep;
  std::size_t product = 1;
  for (const SweepAxis& a : s.axes) {
    if (a.values.empty() || a.values.size() != a.labels.size()) return "axis " + a.key + " with bad value/label lists";
    for (const std::string& v : a.values)
      if (std::string e = check_literal(a.key, v); !e.empty()) return e;
    product *= a.values.size();
  }
  const std::vector<SweepRun> runs = expand_sweep(s);
  if (runs.size() != product) return "expand_sweep gave " + std::to_string(runs.size()) + " runs, not " + std::to_string(product);
  std::set<std::string> ids;
  for (const SweepRun& r : runs)
    if (!ids.insert(r.id).second) return "two runs share the id " + r.id;
  if (runs.size() <= kMaxRunsChecked) {
    std::vector<std::string> notes;
    const std::vector<std::string> errors = check_sweep_runs(s, runs, &notes);
    if (std::string e = check_lines(errors, "run errors"); !e.empty()) return e;
    if (std::string e = check_lines(notes, "run notes"); !e.empty()) return e;
  }
  return "";
}

}  // namespace rw::fuzz
