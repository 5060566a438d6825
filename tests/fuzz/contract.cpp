#include "tests/fuzz/contract.hpp"

#include "cases/config/case_writer.hpp"

namespace rw::fuzz {

std::filesystem::path data_dir() { return std::filesystem::path(RAILWELD_SOURCE_DIR) / "cases"; }

std::string check_lines(const std::vector<std::string>& lines, const std::string& what) {
  for (const std::string& l : lines) {
    if (l.empty()) return what + ": an empty line";
    for (const char c : l)
      if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f)
        return what + ": a line with the control character " + std::to_string(static_cast<int>(c)) + ": " + l;
  }
  return "";
}

std::string check_case_load(const CaseLoad& load) {
  if (std::string e = check_lines(load.errors, "errors"); !e.empty()) return e;
  if (std::string e = check_lines(load.notes, "notes"); !e.empty()) return e;
  if (!load.ok()) return "";
  const std::string text = case_to_toml(load.config);
  case_to_json(load.config);
  const CaseLoad again = load_case_text(text, "resolved.toml", data_dir());
  if (!again.ok()) return "the resolved case does not load back: " + again.errors.front() + "\n" + text;
  if (case_hash(again.config) != case_hash(load.config)) return "the resolved case loads back with another hash\n" + text;
  if (const std::string text2 = case_to_toml(again.config); text2 != text)
    return "the resolved case loads back to another text\n--- first\n" + text + "--- again\n" + text2;
  return "";
}

}  // namespace rw::fuzz
