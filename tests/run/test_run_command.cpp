// `railweld run` end to end on a small coarse model (7 mm contact elements, 3.9 m of
// rail: 26k elements), short passes: straight rail, a 0.3 mm weld, the stability
// guard, thread-count independence. Each run settles first, the costly part: the
// physics runs settle to 3e-2 of the wheel load (the relaxation stalls near 2 % on
// these meshes, an open problem; a 3 % start-up imbalance is inside the straight-rail
// band below; test_settling checks 4e-3), the guard and
// thread runs, which check no physics, to 0.3. Cost (justified: end-to-end runs are
// the point of these tests): the two physics runs take 10-20 thousand steps each
// (settling + 0.15 / 0.4 m of rolling), a few minutes each on two idle cores.
#include "run_fixture.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace {

using rw::test::railweld;
using rw::test::read_csv;
using rw::test::read_text;
using rw::test::test_dir;

const std::string kSmall = std::string(rw::test::kShortRun) +
                           " --set rail.length_m=3.9 --set mesh.contact_size_m=0.007 --set mesh.coarse_size_m=0.06"
                           "";

std::string run_args(const std::filesystem::path& out, const std::string& sets) {
  return "run " RAILWELD_SOURCE_DIR "/cases/demo.toml " + kSmall + " " + sets + " --out " + out.string();
}

int check_run_py(const std::filesystem::path& dir, const std::string& args) {
  const std::string cmd = "/usr/bin/python3 " CHECK_RUN_PY " " + dir.string() + " " + args + " > " + dir.string() +
                          ".py.log 2>&1";
  const int r = std::system(cmd.c_str());
  return WIFEXITED(r) ? WEXITSTATUS(r) : -1;
}

double json_number(const std::string& json, const std::string& key) {
  const std::size_t k = json.find("\"" + key + "\": ");
  if (k == std::string::npos) return std::nan("");
  return std::stod(json.substr(k + key.size() + 4));
}

// Straight rail (weld.shape = "none") at 300 km/h from x = -0.5 m to -0.35 m, the
// band checked from -0.45 m (0.05 m = 0.6 ms after the start: the wheel is given its
// spin and the suspension its stiffness at the start). On a smooth rail the only excitation is the fastener passing (the
// support stiffness varies over a span) and the mesh's own faceting of the wheel and
// rail (7 mm facets): the vertical force stays within +-10 % of static here (the
// coarse mesh's faceting ripple; on the medium mesh it is smaller), and the energy
// residual below 1 % (issue 5 test 2).
TEST(RunCommand, StraightRailForceStaysNearStatic) {
  const auto out = test_dir("straight");
  ASSERT_EQ(railweld(run_args(out, "--set weld.shape=none --set run.speed_kmh=300 --set run.start_x_m=-0.5 "
                                   "--set run.end_x_m=-0.35 --set run.settle_tolerance=0.03"),
                     out.string() + ".log"),
            0)
      << read_text(out.string() + ".log");
  const std::string s = read_text(out / "summary.json");
  const double fstatic = json_number(s, "static_wheel_load_kN") * 1e3;
  const auto h = read_csv(out / "history.csv");
  double lo = 1e30, hi = -1e30;
  for (std::size_t i = 0; i < h.at("x_m").size(); ++i)
    if (h.at("x_m")[i] >= -0.45) lo = std::min(lo, h.at("Fz_N")[i]), hi = std::max(hi, h.at("Fz_N")[i]);
  std::printf("straight rail: Fz in [%.2f, %.2f] kN, static %.2f kN\n", lo * 1e-3, hi * 1e-3, fstatic * 1e-3);
  EXPECT_GT(lo, 0.90 * fstatic);
  EXPECT_LT(hi, 1.10 * fstatic);
  EXPECT_LT(json_number(s, "max_residual_ratio"), 0.01);
}

// 0.3 mm weld at 300 km/h (issue 5 test 3): P1 above the static load, and every
// force figure of the summary recomputed from history.csv by an independent Python
// script (check_run.py: json + csv + VTK's XML reader for the field files).
TEST(RunCommand, WeldRunSummaryAgreesWithHistory) {
  const auto out = test_dir("weld03");
  ASSERT_EQ(railweld(run_args(out, "--set weld.short_wave_depth_mm=0.3 --set run.speed_kmh=300 "
                                   "--set run.start_x_m=-0.25 --set run.end_x_m=0.15 --set run.settle_tolerance=0.03"),
                     out.string() + ".log"),
            0)
      << read_text(out.string() + ".log");
  EXPECT_EQ(check_run_py(out, "--p1-above-static"), 0) << read_text(out.string() + ".py.log");
}

// Stability guard: an absurd fixed step (1e-5 s, some 20 times the critical one)
// blows up within a few steps: exit 4, summary "failed" with the diagnosis, and the
// partial files readable (check_run.py reads them).
TEST(RunCommand, AbsurdTimeStepStopsWithExitFourAndValidFiles) {
  const auto out = test_dir("guard");
  const int rc = railweld(run_args(out, "--set solver.fixed_time_step_s=1e-5 --set run.start_x_m=-0.5 "
                                        "--set run.end_x_m=-0.2 --set run.settle_tolerance=0.3"),
                          out.string() + ".log");
  EXPECT_EQ(rc, 4) << read_text(out.string() + ".log");
  const std::string s = read_text(out / "summary.json");
  EXPECT_NE(s.find("\"status\": \"failed\""), std::string::npos) << s.substr(0, 600);
  EXPECT_NE(s.find("likely cause"), std::string::npos);
  EXPECT_EQ(check_run_py(out, "--expect-status failed"), 0) << read_text(out.string() + ".py.log");
}

// 1 and 2 OpenMP threads give the same history.csv, byte for byte.
TEST(RunCommand, OneAndTwoThreadsGiveTheSameHistory) {
  const std::string sets = "--set weld.shape=none --set run.start_x_m=-0.5 "
                           "--set run.end_x_m=-0.46 --set output.fields=false --set run.settle_tolerance=0.3";
  const auto one = test_dir("threads1"), two = test_dir("threads2");
  ASSERT_EQ(railweld(run_args(one, sets + " --threads 1"), one.string() + ".log"), 0) << read_text(one.string() + ".log");
  ASSERT_EQ(railweld(run_args(two, sets + " --threads 2"), two.string() + ".log"), 0) << read_text(two.string() + ".log");
  const std::string a = read_text(one / "history.csv"), b = read_text(two / "history.csv");
  EXPECT_GT(a.size(), 100u);
  EXPECT_TRUE(a == b) << "history.csv differs between 1 and 2 threads";
}

}  // namespace
