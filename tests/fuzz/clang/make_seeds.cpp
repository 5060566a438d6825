// Writes what the schema gives the fuzzers, so they follow the schema as keys are
// added: DIR/schema.dict (libFuzzer dictionary: every dotted key, leaf, section
// header, choice, and the sweep file's own keys), DIR/set_argument/ (one
// `key=default` argument per case key, the --set target's seed corpus) and
// DIR/mesh_profiles/ (a nearly nominal crown, tread and weld of 20 points each,
// in mesh_target.cpp's byte layout).
//   make_seeds DIR
#include "cases/config/case_config.hpp"
#include "cases/config/schema.hpp"
#include "cases/config/sweep.hpp"

#include <filesystem>
#include <fstream>
#include <iostream>
#include <set>

namespace {

// A libFuzzer dictionary entry: "..." with backslashes and quotes escaped.
std::string entry(const std::string& s) {
  std::string out = "\"";
  for (const char c : s) {
    if (c == '\\' || c == '"') out += '\\';
    out += c;
  }
  return out + "\"";
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: make_seeds DIR\n";
    return 2;
  }
  const std::filesystem::path dir = argv[1];
  std::filesystem::create_directories(dir / "set_argument");
  std::filesystem::create_directories(dir / "mesh_profiles");
  for (char mode = 0; mode < 3; ++mode) {
    // mode, 3 + 17 points, scale 1e-7 m, no x jitter, ends in place, perturbations 0.
    std::string bytes = {mode, 17, 0, 0, 0, '\x80', 0, '\x80', 0};
    bytes += std::string(2 * 20, '\x80');
    std::ofstream(dir / "mesh_profiles" / ("seed_" + std::to_string(mode)), std::ios::binary) << bytes;
  }
  std::set<std::string> words = {"[sweep]", "[set]", "[grid]", "[fit]", "[grinding]", "from", "to", "step", "true",
                                 "false", "inf", "nan", "1e308", "-0.0", "0x7fffffffffffffff", "\"\"\"", "'''"};
  for (const std::string& k : rw::sweep_file_keys()) {
    words.insert(k);
    words.insert(k.substr(k.find('.') + 1));
  }
  const rw::CaseConfig defaults;
  int n = 0;
  for (const rw::KeySpec& k : rw::case_schema()) {
    words.insert(k.name);
    words.insert("\"" + k.name + "\"");
    words.insert(std::string(k.leaf()));
    words.insert("[" + std::string(k.section()) + "]");
    for (const std::string& c : k.choices) words.insert("\"" + c + "\"");
    std::ofstream(dir / "set_argument" / ("seed_" + std::to_string(n++))) << k.name << "="
                                                                       << rw::format_value(k.get(defaults), rw::ValueStyle::kToml);
  }
  std::ofstream dict(dir / "schema.dict");
  for (const std::string& w : words) dict << entry(w) << "\n";
  return dict ? 0 : 1;
}
