// Error and note lines are printed one per line to a terminal; text taken from
// the input (a --set argument, a TOML key, a CSV line, toml++'s description of a
// syntax error quoting the offending byte) may hold control characters.
#pragma once

#include <string>
#include <string_view>

namespace rw {

// `text` with every control character (ASCII < 0x20 and 0x7f) written as an escape
// (\n, \r, \t, else \xHH), so that a message stays one printable line.
std::string message_line(std::string_view text);

}  // namespace rw
