// The case schema: one KeySpec per case-file key ("run.speed_kmh"), in the
// order of cases/README.md. It is the single source of truth for the loader's
// validation, the key listings (`railweld keys`, the README table), the
// resolved-case writers and the case hash; the defaults are read from a
// default-constructed CaseConfig through each key's accessor.
// The table is built once and lives for the program (case_schema() returns a
// reference to it); KeySpec accessors borrow the CaseConfig they are given.
#pragma once

#include "cases/config/case_config.hpp"

#include <array>
#include <cstdint>
#include <functional>
#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <variant>
#include <vector>

namespace rw {

enum class KeyKind {
  kNumber,     // double; TOML integer or float
  kInteger,    // int64; TOML integer
  kBool,
  kString,     // free text
  kChoice,     // one of KeySpec::choices (matched case-insensitively, stored canonical)
  kProfile,    // a built-in profile name from KeySpec::choices, or a path to a .csv file
  kCsvPath,    // a path to a .csv file, or "" for none
  kPairTable,  // array of [a, b] number pairs
};

using PairTable = std::vector<std::array<double, 2>>;
using KeyValue = std::variant<double, std::int64_t, bool, std::string, PairTable>;

// A closed, open or half-open interval; infinite ends mean unbounded.
struct NumberRange {
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  bool lo_open = false;
  bool hi_open = false;

  bool contains(double v) const;
  std::string text() const;  // "> 0", ">= 0", "(0, 1]", "any"
};

struct KeySpec {
  std::string name;  // dotted: "run.speed_kmh", "materials.rail.E_Pa"
  KeyKind kind = KeyKind::kNumber;
  std::string unit;  // "km/h", "m", "" when dimensionless or not a number
  NumberRange range;                 // kNumber, kInteger
  std::vector<std::string> choices;  // kChoice: allowed values; kProfile: built-in names
  // kProfile: names users may expect that are not built in, with the reason (an error names it).
  std::vector<std::pair<std::string, std::string>> unavailable;
  std::string doc;                   // one or two sentences for the README and `railweld keys`
  std::string default_note;          // replaces the printed default when it depends on other keys
  bool hashed = true;                // false for labels that cannot change results (case.name)

  // Extra rule beyond `range` (e.g. "0 or >= 10"): "" when valid, else what is wrong.
  std::function<std::string(const KeyValue&)> extra_check;
  std::string extra_range_text;  // how the README states that rule

  // The key has an effect only while another key has one of some values
  // (weld.short_wave_depth_mm only with weld.shape = "standard"); see unused_reason.
  struct Condition {
    std::string key;
    std::vector<std::string> values;
  };
  std::optional<Condition> used_when;

  // File kinds: the content read from the file, in a canonical text, for the hash.
  std::function<std::string(const CaseConfig&)> content_digest;

  std::function<KeyValue(const CaseConfig&)> get;
  std::function<void(CaseConfig&, const KeyValue&)> set;

  std::string_view section() const;  // "run", "materials.rail"
  std::string_view leaf() const;     // "speed_kmh"
};

// The case schema, in documentation order.
const std::vector<KeySpec>& case_schema();

// The spec of a dotted key, or nullptr.
const KeySpec* find_case_key(std::string_view name);

// The sections in schema order: "case", "vehicle", ..., "materials.rail", ...
const std::vector<std::string>& case_sections();

// A section ("run", "materials.rail") or a table that holds sections ("materials").
bool is_case_table(std::string_view name);

// For a key the schema does not have: "unknown key (did you mean run.speed_kmh?)"
// (typos, a unit suffix left off, the right key in another section), or the
// keys of its section when nothing is close.
std::string unknown_key_message(std::string_view key);

// For a table that is not a section: "unknown section (did you mean [wheel]?)".
std::string unknown_section_message(std::string_view name);

// "a number > 0 [km/h]", "one of \"standard\", \"csv\", \"none\"", ...
std::string expected_text(const KeySpec& spec);

// Why the key has no effect in case c: "it has no effect with weld.shape = \"none\"",
// or "" when it is used. The loader refuses such a key when the case states
// it (see case_loader.hpp); the writers comment it out.
std::string unused_reason(const KeySpec& spec, const CaseConfig& c);

// The condition of used_when as text, "weld.shape = \"standard\"", or "" for a key that is always used.
std::string used_when_text(const KeySpec& spec);

// Checks a value of the kind's C++ type against the spec (range, choices,
// extra rule) and puts choices into their canonical spelling. Returns "" when
// valid, else "what is wrong (expected ...)".
std::string check_value(const KeySpec& spec, KeyValue& value);

enum class ValueStyle {
  kToml,  // a TOML literal: 330.0, "standard", [[0.0, 8e8]]
  kJson,  // a JSON literal
  kText,  // for people: 330, "standard"
};
std::string format_value(const KeyValue& value, ValueStyle style);

// Shortest decimal text that reads back to exactly v ("0.1", "1.176e6", "330").
std::string shortest_number(double v);

}  // namespace rw
