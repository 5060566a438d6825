#include "cases/config/toml_convert.hpp"

#include "cases/config/case_loader.hpp"

#include <cmath>

namespace rw {

namespace {

// TOML integers that a double holds exactly.
constexpr std::int64_t kMaxExactInteger = std::int64_t{1} << 53;

std::optional<double> as_number(const toml::node& n) {
  if (const auto* i = n.as_integer()) {
    const std::int64_t v = i->get();
    if (v > kMaxExactInteger || v < -kMaxExactInteger) return std::nullopt;
    return static_cast<double>(v);
  }
  if (const auto* f = n.as_floating_point()) return f->get();
  return std::nullopt;
}

}  // namespace

std::string describe_node(const toml::node& node) {
  switch (node.type()) {
    case toml::node_type::string: return "a string (" + format_value(KeyValue(std::string(node.as_string()->get())), ValueStyle::kText) + ")";
    case toml::node_type::integer: return "an integer (" + std::to_string(node.as_integer()->get()) + ")";
    case toml::node_type::floating_point: return "a float (" + shortest_number(node.as_floating_point()->get()) + ")";
    case toml::node_type::boolean: return std::string("a boolean (") + (node.as_boolean()->get() ? "true" : "false") + ")";
    case toml::node_type::table: return "a table";
    case toml::node_type::array: return "an array";
    case toml::node_type::date:
    case toml::node_type::time:
    case toml::node_type::date_time: return "a date/time";
    case toml::node_type::none: break;
  }
  return "nothing";
}

std::string node_to_value(const KeySpec& spec, const toml::node& node, KeyValue& out) {
  const std::string wrong = "got " + describe_node(node) + " (expected " + expected_text(spec) + ")";
  switch (spec.kind) {
    case KeyKind::kNumber:
      if (const auto v = as_number(node)) {
        out = *v;
        return "";
      }
      return wrong;
    case KeyKind::kInteger:
      if (const auto* i = node.as_integer()) {
        out = i->get();
        return "";
      }
      return wrong;
    case KeyKind::kBool:
      if (const auto* b = node.as_boolean()) {
        out = b->get();
        return "";
      }
      return wrong;
    case KeyKind::kString:
    case KeyKind::kChoice:
    case KeyKind::kProfile:
    case KeyKind::kCsvPath:
      if (const auto* s = node.as_string()) {
        out = std::string(s->get());
        return "";
      }
      return wrong;
    case KeyKind::kPairTable: {
      const auto* rows = node.as_array();
      if (!rows) return wrong;
      PairTable t;
      for (std::size_t i = 0; i < rows->size(); ++i) {
        const auto* row = (*rows)[i].as_array();
        std::optional<double> a, b;
        if (row && row->size() == 2) a = as_number((*row)[0]), b = as_number((*row)[1]);
        if (!a || !b)
          return "row " + std::to_string(i + 1) + " is " + describe_node((*rows)[i]) + " (expected " +
                 expected_text(spec) + ", each row [a, b] of two numbers)";
        t.push_back({*a, *b});
      }
      out = std::move(t);
      return "";
    }
  }
  return wrong;
}

int key_line(const toml::key& key) { return static_cast<int>(key.source().begin.line); }

std::string toml_library_version() {
  return std::to_string(TOML_LIB_MAJOR) + "." + std::to_string(TOML_LIB_MINOR) + "." + std::to_string(TOML_LIB_PATCH);
}

}  // namespace rw
