#include "cases/config/case_loader.hpp"

#include "cases/config/cross_checks.hpp"
#include "cases/config/csv_inputs.hpp"
#include "cases/config/message_line.hpp"
#include "cases/config/schema.hpp"
#include "cases/config/suggest.hpp"
#include "cases/config/text_file.hpp"
#include "cases/config/toml_convert.hpp"

#include <algorithm>
#include <cstdint>
#include <map>
#include <set>
#include <utility>

namespace rw {

namespace fs = std::filesystem;

namespace {

// Well-formed UTF-8 (RFC 3629: no overlong forms, no surrogates, at most U+10FFFF).
bool is_valid_utf8(std::string_view s) {
  std::size_t i = 0;
  while (i < s.size()) {
    const auto c = static_cast<unsigned char>(s[i]);
    const int n = c < 0x80 ? 0 : (c >> 5) == 0x6 ? 1 : (c >> 4) == 0xE ? 2 : (c >> 3) == 0x1E ? 3 : -1;
    if (n < 0 || (n > 0 && i + static_cast<std::size_t>(n) >= s.size())) return false;
    std::uint32_t cp = n == 0 ? c : c & (0x3F >> n);
    for (int k = 1; k <= n; ++k) {
      const auto d = static_cast<unsigned char>(s[i + static_cast<std::size_t>(k)]);
      if ((d >> 6) != 0x2) return false;
      cp = (cp << 6) | (d & 0x3F);
    }
    constexpr std::uint32_t kMin[] = {0, 0x80, 0x800, 0x10000};
    if (cp < kMin[n] || cp > 0x10FFFF || (cp >= 0xD800 && cp <= 0xDFFF)) return false;
    i += static_cast<std::size_t>(n) + 1;
  }
  return true;
}

// Where a value came from: the case file (source 0) at a line, or override number `source`.
struct Origin {
  std::string label;  // "demo.toml:12", "--set run.speed_kmh=3"
  int source = 0;
  int line = 0;
};

struct Diagnostic {
  int source;
  int line;
  std::string text;
};

bool is_text_kind(KeyKind k) {
  return k == KeyKind::kString || k == KeyKind::kChoice || k == KeyKind::kProfile || k == KeyKind::kCsvPath;
}

std::string_view trim(std::string_view s) {
  const auto first = s.find_first_not_of(" \t");
  if (first == std::string_view::npos) return {};
  return s.substr(first, s.find_last_not_of(" \t") - first + 1);
}

class Loader {
 public:
  Loader(std::string label, fs::path base_dir) : label_(std::move(label)), base_dir_(std::move(base_dir)) {}

  void read_text(std::string_view text) {
    toml::table root;
    try {
      root = toml::parse(text, label_);
    } catch (const toml::parse_error& e) {
      const int line = static_cast<int>(e.source().begin.line);
      add(0, line,
          label_ + ":" + std::to_string(line) + ": TOML syntax error at column " +
              std::to_string(e.source().begin.column) + ": " + std::string(e.description()));
      file_parsed_ = false;
      return;
    }
    walk(root, "");
  }

  void read_override(const Override& ov, int index) {
    const Origin o{ov.origin.empty() ? "--set " + ov.key + "=" + ov.value : ov.origin, index + 1, 0};
    const KeySpec* spec = find_case_key(ov.key);
    if (!spec) {
      error(o, ov.key, unknown_key_message(ov.key));
      return;
    }
    KeyValue value;
    const bool quoted = !ov.value.empty() && (ov.value.front() == '"' || ov.value.front() == '\'');
    if (is_text_kind(spec->kind) && !quoted) {
      if (!is_valid_utf8(ov.value)) {  // the resolved case must load back (TOML is UTF-8)
        error(o, spec->name, "the value is not valid UTF-8 text (expected a UTF-8 string)");
        bad_.insert(spec->name);
        return;
      }
      value = ov.value;  // a bare word: --set weld.shape=csv
    } else {
      toml::table t;
      try {
        t = toml::parse("value = " + ov.value);
      } catch (const toml::parse_error&) {
      }
      const toml::node* node = t.size() == 1 ? t.get("value") : nullptr;
      if (!node) {
        error(o, spec->name, "cannot read `" + ov.value + "` as a value (expected " + expected_text(*spec) + ")");
        bad_.insert(spec->name);
        return;
      }
      if (const std::string problem = node_to_value(*spec, *node, value); !problem.empty()) {
        error(o, spec->name, problem);
        bad_.insert(spec->name);
        return;
      }
    }
    apply(*spec, std::move(value), o, ov.base_dir);
  }

  CaseLoad finish() {
    if (file_parsed_) {
      resolve_presets();
      read_csv_files();
      check_unused_keys();
      check_rules();
    }
    std::stable_sort(diagnostics_.begin(), diagnostics_.end(), [](const Diagnostic& a, const Diagnostic& b) {
      return std::pair(a.source, a.line) < std::pair(b.source, b.line);
    });
    CaseLoad result;
    for (Diagnostic& d : diagnostics_) result.errors.push_back(std::move(d.text));
    result.notes = std::move(notes_);
    for (const KeySpec& k : case_schema())
      if (stated_.count(k.name)) result.stated_keys.push_back(k.name);
    result.config = std::move(config_);
    return result;
  }

 private:
  void add(int source, int line, const std::string& text) { diagnostics_.push_back({source, line, message_line(text)}); }

  void error(const Origin& o, std::string_view key, const std::string& message) {
    add(o.source, o.line, o.label + ": " + std::string(key) + ": " + message);
  }

  Origin file_origin(int line) const { return {label_ + ":" + std::to_string(line), 0, line}; }

  void walk(const toml::table& table, const std::string& prefix) {
    for (const auto& [key, node] : table) {
      const std::string name = prefix.empty() ? std::string(key.str()) : prefix + "." + std::string(key.str());
      const Origin o = file_origin(key_line(key));
      if (const KeySpec* spec = find_case_key(name)) {
        KeyValue value;
        if (const std::string problem = node_to_value(*spec, node, value); !problem.empty()) {
          error(o, name, problem);
          bad_.insert(name);
        } else {
          apply(*spec, std::move(value), o, base_dir_);
        }
      } else if (is_case_table(name)) {
        if (const toml::table* sub = node.as_table())
          walk(*sub, name);
        else
          error(o, name, "got " + describe_node(node) + " (expected the table [" + name + "])");
      } else if (node.is_table()) {
        error(o, name, unknown_section_message(name));
      } else {
        error(o, name, unknown_key_message(name));
      }
    }
  }

  void apply(const KeySpec& spec, KeyValue value, const Origin& o, const fs::path& base_dir) {
    if (const std::string problem = check_value(spec, value); !problem.empty()) {
      error(o, spec.name, problem);
      bad_.insert(spec.name);
      return;
    }
    const bool is_path = (spec.kind == KeyKind::kProfile || spec.kind == KeyKind::kCsvPath) &&
                         !std::get<std::string>(value).empty() &&
                         std::find(spec.choices.begin(), spec.choices.end(), std::get<std::string>(value)) ==
                             spec.choices.end();
    if (is_path) {
      const fs::path given = std::get<std::string>(value);
      const fs::path shown = (given.is_absolute() ? given : base_dir / given).lexically_normal();
      std::error_code ec;
      const fs::path absolute = fs::absolute(shown, ec);
      shown_path_[spec.name] = shown.string();
      value = (ec ? shown : absolute.lexically_normal()).string();
    }
    spec.set(config_, value);
    stated_[spec.name] = o;
  }

  void resolve_presets() {
    const MeshPresetSizes sizes = mesh_preset_sizes(config_.mesh.preset);
    if (!stated_.count("mesh.contact_size_m")) config_.mesh.contact_size_m = sizes.contact_size_m;
    if (!stated_.count("mesh.coarse_size_m")) config_.mesh.coarse_size_m = sizes.coarse_size_m;
  }

  // Reports the outcome of reading the CSV that `key` names; marks the key bad on failure.
  void report_csv(const std::string& key, const CsvReadResult& r, const std::string& columns) {
    const Origin& o = stated_.at(key);
    if (!r.opened)
      error(o, key, "cannot read " + shown_path_[key] + ": " + r.open_error + " (expected a readable .csv file of " +
                        columns + " points)");
    for (const std::string& e : r.errors) add(o.source, o.line, e);
    if (!r.ok()) bad_.insert(key);
  }

  void read_csv_files() {
    for (auto [key, profile] : {std::pair{"wheel.profile", &config_.wheel.profile},
                                std::pair{"rail.profile", &config_.rail.profile}}) {
      if (!stated_.count(key) || bad_.count(key) || profile->csv_path.empty()) continue;
      report_csv(key, read_profile_csv(profile->csv_path, shown_path_[key], key, profile->points), "(y_m, z_m)");
    }
    const std::string weld_key = "weld.profile_csv";
    if (stated_.count(weld_key) && !bad_.count(weld_key) && config_.weld.shape == WeldShape::kCsv &&
        !config_.weld.profile_csv.empty())
      report_csv(weld_key,
                 read_weld_csv(config_.weld.profile_csv, shown_path_[weld_key], weld_key, config_.weld.profile_points),
                 "(x_m, z_mm)");
  }

  void check_unused_keys() {
    for (const auto& [key, origin] : stated_) {
      const KeySpec* spec = find_case_key(key);
      if (bad_.count(key)) continue;
      const std::string reason = unused_reason(*spec, config_);
      if (reason.empty()) continue;
      const auto decider = stated_.find(spec->used_when->key);
      if (decider != stated_.end() && decider->second.source > origin.source)
        notes_.push_back(message_line(origin.label + ": " + key + ": note: " + reason + " (" + decider->second.label + ")"));
      else
        error(origin, key, "is stated but " + reason + " (expected the key left out, or the setting that uses it)");
    }
  }

  // The key stated last among `keys` (the file's later line, or the later override), or nullptr.
  const std::string* last_stated(const std::vector<std::string>& keys) const {
    const std::string* last = nullptr;
    for (const std::string& k : keys) {
      const auto it = stated_.find(k);
      if (it == stated_.end()) continue;
      const Origin& o = it->second;
      if (!last || std::pair(o.source, o.line) > std::pair(stated_.at(*last).source, stated_.at(*last).line))
        last = &it->first;
    }
    return last;
  }

  void check_rules() {
    for (const CrossCheck& rule : case_cross_checks()) {
      const auto is_bad = [&](const std::string& k) { return bad_.count(k) > 0; };
      if (std::any_of(rule.keys.begin(), rule.keys.end(), is_bad) ||
          std::any_of(rule.context.begin(), rule.context.end(), is_bad))
        continue;
      const std::string problem = rule.problem(config_);
      if (problem.empty()) continue;
      // Blame a conflicting key the user stated; else the setting that made the rule apply.
      const std::string* blamed = last_stated(rule.keys);
      if (!blamed) blamed = last_stated(rule.context);
      if (blamed)
        error(stated_.at(*blamed), *blamed, problem);
      else
        add(0, 0, label_ + ": " + rule.keys.front() + ": " + problem + " [all defaults]");
    }
  }

  std::string label_;
  fs::path base_dir_;
  bool file_parsed_ = true;
  CaseConfig config_;
  std::map<std::string, Origin> stated_;      // key -> where it was stated last
  std::set<std::string> bad_;                 // keys with an invalid value
  std::map<std::string, std::string> shown_path_;  // path keys -> the path as shown in messages
  std::vector<Diagnostic> diagnostics_;
  std::vector<std::string> notes_;
};

}  // namespace

std::string parse_set_argument(std::string_view argument, Override& out) {
  const auto eq = argument.find('=');
  const std::string_view key = eq == std::string_view::npos ? std::string_view{} : trim(argument.substr(0, eq));
  if (key.empty())
    return message_line("--set " + std::string(argument) + ": cannot read the override (expected --set section.key=value)");
  out = Override{std::string(key), std::string(trim(argument.substr(eq + 1))), {}, {}};
  return "";
}

CaseLoad load_case_text(std::string_view toml, const std::string& label, const fs::path& base_dir,
                        const std::vector<Override>& overrides) {
  Loader loader(label, base_dir);
  loader.read_text(toml);
  for (std::size_t i = 0; i < overrides.size(); ++i) loader.read_override(overrides[i], static_cast<int>(i));
  return loader.finish();
}

CaseLoad load_case(const fs::path& file, const std::vector<Override>& overrides) {
  std::string text, why;
  if (!read_text_file(file, text, why)) {
    CaseLoad failed;
    failed.errors.push_back(message_line(file.string() + ": cannot read the case file: " + why + " (expected a readable TOML file)"));
    return failed;
  }
  return load_case_text(text, file.string(), file.parent_path(), overrides);
}

}  // namespace rw
