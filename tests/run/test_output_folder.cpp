// Overwrite refusal: a folder holding another case's results is refused (exit 2,
// nothing changed) unless --force; the same case, an empty or a missing folder is free.
#include "run_fixture.hpp"

#include "cases/config/case_loader.hpp"
#include "cases/config/case_writer.hpp"
#include "cases/run/output_folder.hpp"

#include <gtest/gtest.h>

namespace {

rw::CaseConfig config_from(const std::string& toml) {
  const rw::CaseLoad l = rw::load_case_text(toml, "t.toml", RAILWELD_SOURCE_DIR);
  EXPECT_TRUE(l.ok());
  return l.config;
}

TEST(OutputFolder, FreeWhenMissingEmptyOrSameCase) {
  const auto dir = rw::test::test_dir("folder_same");
  const rw::CaseConfig c = config_from("[run]\nspeed_kmh = 300\n");
  EXPECT_EQ(rw::check_output_folder(dir, c, false), "");
  std::filesystem::create_directories(dir);
  EXPECT_EQ(rw::check_output_folder(dir, c, false), "");
  std::ofstream(dir / "case.toml") << rw::case_to_toml(c);
  EXPECT_EQ(rw::check_output_folder(dir, c, false), "");
}

TEST(OutputFolder, RefusesAnotherCaseUnlessForced) {
  const auto dir = rw::test::test_dir("folder_other");
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "case.toml") << rw::case_to_toml(config_from("[run]\nspeed_kmh = 250\n"));
  const rw::CaseConfig c = config_from("[run]\nspeed_kmh = 300\n");
  const std::string why = rw::check_output_folder(dir, c, false);
  EXPECT_NE(why.find("another case"), std::string::npos) << why;
  EXPECT_NE(why.find("--force"), std::string::npos) << why;
  EXPECT_EQ(rw::check_output_folder(dir, c, true), "");
}

TEST(OutputFolder, RefusesAFolderThatIsNotARun) {
  const auto dir = rw::test::test_dir("folder_foreign");
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "notes.txt") << "mine\n";
  EXPECT_NE(rw::check_output_folder(dir, rw::CaseConfig{}, false).find("not a railweld run folder"), std::string::npos);
}

// Through the command: exit 2, the other case's files untouched.
TEST(OutputFolder, RunCommandRefusesWithExitTwo) {
  const auto dir = rw::test::test_dir("folder_cli");
  std::filesystem::create_directories(dir);
  const std::string other = rw::case_to_toml(config_from("[run]\nspeed_kmh = 250\n"));
  std::ofstream(dir / "case.toml") << other;
  const int rc = rw::test::railweld("run " RAILWELD_SOURCE_DIR "/cases/demo.toml --quiet --out " + dir.string(),
                                    dir.string() + ".log");
  EXPECT_EQ(rc, 2);
  EXPECT_EQ(rw::test::read_text(dir / "case.toml"), other);
  EXPECT_FALSE(std::filesystem::exists(dir / "summary.json"));
  EXPECT_NE(rw::test::read_text(dir.string() + ".log").find("another case"), std::string::npos);
}

}  // namespace
