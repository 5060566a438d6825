// A small JSON reader (RFC 8259) for railweld's own summary files: the whole
// document as a tree of owned values, and look-up by dotted path
// ("force.min_kN"). Numbers are doubles; \u escapes outside ASCII become
// UTF-8. Throws JsonError "FILE:LINE: what" for malformed text.
#pragma once

#include <filesystem>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

namespace rw::pictures {

struct JsonError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct JsonValue;
using JsonArray = std::vector<JsonValue>;
using JsonObject = std::map<std::string, JsonValue, std::less<>>;

struct JsonValue {
  std::variant<std::nullptr_t, bool, double, std::string, std::shared_ptr<JsonArray>, std::shared_ptr<JsonObject>> v;

  bool is_null() const { return std::holds_alternative<std::nullptr_t>(v); }
  const double* number() const { return std::get_if<double>(&v); }
  const JsonObject* object() const {
    const auto* p = std::get_if<std::shared_ptr<JsonObject>>(&v);
    return p ? p->get() : nullptr;
  }
  // The value at a dotted path of object keys, or nullptr when a key is missing.
  const JsonValue* at_path(std::string_view path) const;
};

// `label` names the text in errors (the file name).
JsonValue parse_json(std::string_view text, const std::string& label);
JsonValue read_json_file(const std::filesystem::path& file);

}  // namespace rw::pictures
