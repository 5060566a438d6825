// Test helper for check_fit.py: reads "id,depth_mm,speed_kmh,force_kN" rows
// (a header row first) from argv[1], fits rw::sweep::fit_law and writes
// fit_json to argv[2], so numpy can check the fit independently.
#include "cases/sweep/law_fit.hpp"

#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: sweep_fit_tool POINTS.csv FIT.json\n");
    return 2;
  }
  std::ifstream in(argv[1]);
  std::string line;
  std::vector<rw::sweep::FitPoint> points;
  std::getline(in, line);
  while (std::getline(in, line)) {
    std::stringstream s(line);
    rw::sweep::FitPoint p;
    std::string field;
    std::getline(s, p.id, ',');
    std::getline(s, field, ',');
    p.depth_mm = std::stod(field);
    std::getline(s, field, ',');
    p.speed_kmh = std::stod(field);
    std::getline(s, field, ',');
    p.force_kN = std::stod(field);
    points.push_back(p);
  }
  std::ofstream out(argv[2]);
  out << rw::sweep::fit_json({rw::sweep::fit_law("F_max", points)}, 250.0);
  return out ? 0 : 1;
}
