// Small helpers to write JSON text by hand: a number in shortest round-trip
// form (null when not finite or absent) and a quoted, escaped string.
#pragma once

#include <optional>
#include <string>
#include <string_view>

namespace rw::sweep {

std::string json_number(double v);
std::string json_number(const std::optional<double>& v);
std::string json_string(std::string_view s);

}  // namespace rw::sweep
