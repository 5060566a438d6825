// Replays the saved fuzz inputs (tests/fuzz/regressions/TARGET/*: reproducers of
// fixed findings, and hand-written hostile inputs) through the targets' contracts
// (fuzz_targets.hpp), so the fixes stay fixed in the normal (g++) build and the
// ASan + UBSan build. The libFuzzer run itself is the CTest test fuzz.parsers.
#include "tests/fuzz/fuzz_targets.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

namespace {

namespace fs = std::filesystem;

const fs::path kRegressions = fs::path(RAILWELD_SOURCE_DIR) / "tests" / "fuzz" / "regressions";

std::string read_bytes(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(FuzzRegressions, EveryFolderNamesATarget) {
  for (const fs::directory_entry& d : fs::directory_iterator(kRegressions))
    if (d.is_directory()) {
      EXPECT_NE(rw::fuzz::find_target(d.path().filename().string()), nullptr) << d.path();
    }
}

class Replay : public testing::TestWithParam<std::string> {};

TEST_P(Replay, ContractHolds) {
  const rw::fuzz::Target target = rw::fuzz::find_target(GetParam());
  ASSERT_NE(target, nullptr);
  const fs::path dir = kRegressions / GetParam();
  if (!fs::is_directory(dir)) GTEST_SKIP() << "no saved inputs in " << dir;
  for (const fs::directory_entry& f : fs::directory_iterator(dir)) {
    if (!f.is_regular_file() || f.path().filename() == "README.md") continue;
    EXPECT_EQ(target(read_bytes(f.path())), "") << f.path();
  }
}

INSTANTIATE_TEST_SUITE_P(Targets, Replay,
                         testing::Values("case_toml", "set_argument", "sweep_toml", "profile_csv", "weld_csv",
                                         "mesh_profiles"));

}  // namespace
