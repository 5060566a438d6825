// `railweld sweep` through the real binary: a sweep whose runs are all
// complete already launches nothing and writes the results (exit 0); a bad
// option is one error line, exit 2, nothing written.
#include "tests/sweep/synthetic_sweep.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <sys/wait.h>

namespace rw::sweep {
namespace {

namespace fs = std::filesystem;

int run_railweld(const std::string& args, const fs::path& err) {
  const std::string cmd = std::string("'") + RAILWELD_BIN + "' " + args + " 2>'" + err.string() + "'";
  const int status = std::system(cmd.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

std::string read(const fs::path& f) {
  std::ifstream in(f);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(SweepCli, CompleteRunsAreSkippedAndTheResultsWritten) {
  const fs::path dir = test::scratch_dir("cli_complete");
  const auto f = test::make_sweep(dir, {250, 300, 350}, {0.1, 0.2});
  for (const PlannedRun& p : f.plan) {
    test::SyntheticRun r;
    r.case_hash = p.case_hash;
    r.speed_kmh = p.speed_kmh;
    r.depth_mm = p.weld_depth_mm;
    r.max_kN = 90 + p.speed_kmh / 5 + 60 * p.weld_depth_mm;
    test::write_run_folder(p, r);
  }
  const fs::path err = dir / "stderr.txt";
  EXPECT_EQ(run_railweld("sweep '" + (dir / "sweep.toml").string() + "' --out '" + f.out.string() + "' --jobs 2", err), 0)
      << read(err);
  const std::string log = read(err);
  EXPECT_NE(log.find("sweep: 6 runs, 0 to do"), std::string::npos) << log;
  EXPECT_NE(log.find("railweld sweep: 6 complete already, 0 run, 0 failed"), std::string::npos) << log;
  EXPECT_FALSE(fs::exists(f.out / "logs")) << "nothing was launched";
  for (const char* file : {"sweep.csv", "fit.json", "report.md", "report.html", "images/fmax_contour.png"})
    EXPECT_TRUE(fs::exists(f.out / file)) << file;
  // 250-350 km/h: at 350 km/h, 0.1 mm gives 90 + 70 + 6 = 166 kN < 170; 0.2 mm gives 172 kN.
  EXPECT_NE(read(f.out / "report.md").find("250–350 km/h: grind welds whose short-wave bump δ2 exceeds 0.1 mm"),
            std::string::npos);
  fs::remove_all(dir);
}

// The child's command line gives the child the case the sweep planned: the
// same arguments to `railweld check` (without the run-only options), in the
// sweep file's folder as the child runs, print the planned case hash.
TEST(SweepCli, TheChildLoadsThePlannedCase) {
  const fs::path dir = test::scratch_dir("cli_hash");
  const auto f = test::make_sweep(dir, {250, 300}, {0.1, 0.3});
  for (const PlannedRun& p : f.plan) {
    std::vector<std::string> argv = run_argv(f.sweep, p, 1, RunCommand{RAILWELD_BIN, {"check"}});
    ASSERT_EQ(argv[3], "--out");
    ASSERT_EQ(argv[7], "--quiet");
    argv.erase(argv.begin() + 3, argv.begin() + 8);
    std::string cmd = "cd '" + dir.string() + "' &&";
    for (const std::string& a : argv) cmd += " '" + a + "'";
    const fs::path out = dir / "check.txt";
    ASSERT_EQ(std::system((cmd + " >'" + out.string() + "'").c_str()), 0) << cmd;
    const std::string text = read(out);
    EXPECT_NE(text.substr(0, text.find('\n')).find("hash " + p.case_hash), std::string::npos)
        << p.run.id << ": " << text.substr(0, 200);
  }
  fs::remove_all(dir);
}

TEST(SweepCli, BadOptionIsOneLineAndWritesNothing) {
  const fs::path dir = test::scratch_dir("cli_bad");
  const auto f = test::make_sweep(dir, {250, 300}, {0.1});
  const fs::path err = dir / "stderr.txt";
  EXPECT_EQ(run_railweld("sweep '" + (dir / "sweep.toml").string() + "' --out '" + f.out.string() +
                             "' --threads-per-run 0",
                         err),
            2);
  EXPECT_EQ(read(err).rfind("railweld sweep: --threads-per-run 0 is not a thread count (expected an integer 1..1024)\n", 0),
            0u)
      << read(err);
  EXPECT_FALSE(fs::exists(f.out));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace rw::sweep
