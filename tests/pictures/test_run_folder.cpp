// Reading a run folder: history columns by name, the summary's peaks, the
// field outputs' wheel positions (interpolated from the history) and the
// nearest-output rule, and the one-line errors for missing or bad files.
#include "cases/pictures/run_folder.hpp"
#include "tests/pictures/synthetic_run.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

namespace rw::pictures {
namespace {

namespace fs = std::filesystem;

fs::path temp_dir(const std::string& name) { return test::fresh_temp_dir("folder_" + name); }

std::string history_error(const std::string& text) {
  const fs::path d = temp_dir("history");
  std::ofstream(d / "h.csv") << text;
  try {
    read_history(d / "h.csv");
  } catch (const RunFolderError& e) {
    return std::string(e.what()).substr((d / "h.csv").string().size());
  }
  return "";
}

TEST(RunFolder, HistoryColumnsAreFoundByName) {
  const fs::path d = temp_dir("columns");
  std::ofstream(d / "h.csv") << "# comment\nFx_N, x_m ,t_s,Fz_N\n1,-0.5,0,7e4\n2,-0.4,0.001,8e4\n\n3,-0.3,0.002,6e4\n";
  const History h = read_history(d / "h.csv");
  EXPECT_EQ(h.t_s, (std::vector<double>{0, 0.001, 0.002}));
  EXPECT_EQ(h.x_m, (std::vector<double>{-0.5, -0.4, -0.3}));
  EXPECT_EQ(h.fz_N, (std::vector<double>{7e4, 8e4, 6e4}));
  EXPECT_DOUBLE_EQ(position_at(h, 0.0015), -0.35);
  EXPECT_EQ(position_at(h, -1), -0.5);
  EXPECT_EQ(position_at(h, 9), -0.3);
}

TEST(RunFolder, HistoryErrorsNameLineAndColumn) {
  EXPECT_EQ(history_error("t_s,x_m\n0,1\n"), ": no column Fz_N (columns: t_s, x_m)");
  EXPECT_EQ(history_error("t_s,x_m,Fz_N\n0,1,2\n0.1,abc,3\n"), ":3: x_m = \"abc\" is not a finite number");
  EXPECT_EQ(history_error("t_s,x_m,Fz_N\n0,1\n"), ":2: 2 values (expected 3, one per column)");
  EXPECT_EQ(history_error("t_s,x_m,Fz_N\n1,1,2\n0,1,2\n"), ":3: t_s decreases (expected rows in time order)");
  EXPECT_EQ(history_error("t_s,x_m,Fz_N\n"), ": no data rows (expected a header and at least one row)");
}

TEST(RunFolder, NearestFieldOutputAndItsRange) {
  std::vector<FieldOutput> f{{0, -0.2, {}}, {0, -0.1, {}}, {0, 0.0, {}}, {0, 0.1, {}}};
  EXPECT_EQ(nearest_field(f, -0.16), 0u);
  EXPECT_EQ(nearest_field(f, -0.14), 1u);
  EXPECT_EQ(nearest_field(f, 0.149), 3u);  // within half a spacing past the last
  EXPECT_EQ(nearest_field(f, 0.151), std::nullopt);
  EXPECT_EQ(nearest_field(f, -0.26), std::nullopt);
}

TEST(RunFolder, OpensASyntheticRun) {
  const fs::path d = temp_dir("open");
  test::SyntheticRun run;
  test::write_synthetic_run(d, test::make_small_track_mesh(), run);
  const RunFolder r = open_run_folder(d);
  EXPECT_EQ(r.config.case_info.name, "synthetic");
  ASSERT_EQ(r.fields.size(), 9u);
  EXPECT_NEAR(r.fields.front().x_m, -0.2, 1e-9);
  EXPECT_NEAR(r.fields[4].x_m, 0.0, 1e-9);
  EXPECT_NEAR(r.fields.back().x_m, 0.2, 1e-9);
  ASSERT_EQ(r.peaks.size(), 3u);
  EXPECT_EQ(r.peaks[0].label, "P1");
  EXPECT_NEAR(r.peaks[0].x_m, 0.01, 1e-3);   // the synthetic P1 bump is centred at 0.01 m
  EXPECT_NEAR(r.peaks[0].force_N, 110e3, 1e3);

  fs::remove(d / "history.csv");
  fs::remove(d / "summary.json");
  try {
    open_run_folder(d);
    FAIL() << "no error";
  } catch (const RunFolderError& e) {
    EXPECT_EQ(std::string(e.what()), d.string() + ": incomplete run folder, missing history.csv, summary.json (expected "
                                                  "the output of `railweld run` with output.fields = true)");
  }
}

}  // namespace
}  // namespace rw::pictures
