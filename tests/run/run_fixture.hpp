// Test helpers: run build/bin/railweld as a subprocess (std::system) with a case
// and --set overrides into a fresh folder under the build tree, and read a run
// folder's history.csv columns by name. The short coarse runs every test uses
// are in kShortRun (lead-in of run windows included).
#pragma once

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace rw::test {

inline std::filesystem::path test_dir(const std::string& name) {
  const std::filesystem::path d = std::filesystem::path(RAILWELD_TEST_TMP) / name;
  std::filesystem::remove_all(d);
  return d;
}

// Exit code of `railweld ARGS` (stdout/stderr to DIR.log).
inline int railweld(const std::string& args, const std::filesystem::path& log) {
  std::filesystem::create_directories(log.parent_path());
  const std::string cmd = std::string(RAILWELD_BIN) + " " + args + " > " + log.string() + " 2>&1";
  const int r = std::system(cmd.c_str());
  return WIFEXITED(r) ? WEXITSTATUS(r) : -1;
}

inline std::string read_text(const std::filesystem::path& f) {
  std::ifstream in(f, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

inline std::map<std::string, std::vector<double>> read_csv(const std::filesystem::path& f) {
  std::ifstream in(f);
  std::string line;
  std::getline(in, line);
  std::vector<std::string> names;
  std::stringstream h(line);
  for (std::string n; std::getline(h, n, ',');) names.push_back(n);
  std::map<std::string, std::vector<double>> cols;
  while (std::getline(in, line)) {
    std::stringstream r(line);
    std::size_t i = 0;
    for (std::string v; std::getline(r, v, ',') && i < names.size(); ++i) cols[names[i]].push_back(std::stod(v));
  }
  return cols;
}

// A short coarse run, cheap settings shared by the tests: 4 m of rail, no pictures,
// fields only at the start and the end.
inline const char* kShortRun =
    "--quiet --set mesh.preset=coarse --set rail.length_m=4 --set output.images=false "
    "--set run.field_interval_m=1";

}  // namespace rw::test
