// Bad inputs through the real `railweld` binary: each gives exactly one
// one-line error "FILE:LINE: key: ..." (or its --set / file-level form) on
// stderr, exit code 2, and creates nothing in its --out folder.
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;

const std::string kBad = std::string(RAILWELD_SOURCE_DIR) + "/tests/cases/bad/";

struct Outcome {
  int exit_code;
  std::vector<std::string> stderr_lines;
};

std::string quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

Outcome run_railweld(const std::vector<std::string>& args, const fs::path& scratch) {
  const fs::path err = scratch / "stderr.txt";
  std::string cmd = quote(RAILWELD_BIN);
  for (const std::string& a : args) cmd.append(" ").append(quote(a));
  cmd.append(" >/dev/null 2>").append(quote(err.string()));
  const int status = std::system(cmd.c_str());
  Outcome r{WIFEXITED(status) ? WEXITSTATUS(status) : -1, {}};
  std::ifstream in(err);
  for (std::string line; std::getline(in, line);) r.stderr_lines.push_back(line);
  return r;
}

struct BadInput {
  const char* name;            // test name
  std::vector<std::string> args;  // after "railweld"; "@" prefix = a file in tests/cases/bad/
  std::string where;           // expected start: "FILE:LINE" with FILE relative to bad/ ("@x.toml:3"), or "--set ..."
  std::string key;             // the key the line names
  std::string fragment;        // expected text in the message
};

std::string expand(const std::string& s) { return !s.empty() && s[0] == '@' ? kBad + s.substr(1) : s; }

class BadInputTest : public testing::TestWithParam<BadInput> {};

TEST_P(BadInputTest, OneLineErrorExitTwoNothingWritten) {
  const BadInput& b = GetParam();
  const fs::path scratch = fs::temp_directory_path() / ("railweld_bad_" + std::string(b.name));
  fs::remove_all(scratch);
  fs::create_directories(scratch);
  const fs::path out = scratch / "out";
  std::vector<std::string> args;
  for (const std::string& a : b.args) args.push_back(expand(a));
  if (args[0] == "run" || args[0] == "sweep") args.insert(args.end(), {"--out", out.string()});

  const Outcome r = run_railweld(args, scratch);
  EXPECT_EQ(r.exit_code, 2);
  ASSERT_EQ(r.stderr_lines.size(), 2u) << "expected one error line and the summary line";
  const std::string& line = r.stderr_lines[0];
  const std::string prefix = expand(b.where) + ": " + b.key + ": ";
  EXPECT_EQ(line.rfind(prefix, 0), 0u) << line << "\n  does not start with\n" << prefix;
  EXPECT_NE(line.find(b.fragment), std::string::npos) << line << "\n  lacks: " << b.fragment;
  EXPECT_NE(r.stderr_lines[1].find("1 error in"), std::string::npos) << r.stderr_lines[1];
  EXPECT_FALSE(fs::exists(out)) << "an invalid case must write nothing";
  fs::remove_all(scratch);
}

const BadInput kBadInputs[] = {
    {"unknown_key", {"run", "@unknown_key.toml"}, "@unknown_key.toml:3", "run.sped_kmh",
     "unknown key (did you mean run.speed_kmh?)"},
    {"negative_speed", {"run", "@negative_speed.toml"}, "@negative_speed.toml:2", "run.speed_kmh",
     "-300 is out of range (expected a number in (0, 600] [km/h])"},
    {"zero_mass", {"run", "@zero_mass.toml"}, "@zero_mass.toml:2", "vehicle.load_mass_kg",
     "0 is out of range (expected a number in (0, 50000] [kg])"},
    {"negative_friction", {"run", "@negative_friction.toml"}, "@negative_friction.toml:2", "contact.friction",
     "-0.1 is out of range"},
    {"start_after_end", {"run", "@start_after_end.toml"}, "@start_after_end.toml:3", "run.end_x_m",
     "(expected start_x_m < end_x_m)"},
    {"short_not_shorter", {"run", "@short_not_shorter.toml"}, "@short_not_shorter.toml:3", "weld.short_wavelength_m",
     "(expected short_wavelength_m < long_wavelength_m)"},
    {"band_longer_than_rail", {"run", "@band_longer_than_rail.toml"}, "@band_longer_than_rail.toml:2",
     "weld.band_width_m", "the weld band (7 m) is longer than the rail's interior"},
    {"wrong_type_string", {"run", "@wrong_type_string.toml"}, "@wrong_type_string.toml:2", "run.speed_kmh",
     "got a string (\"fast\") (expected a number in (0, 600] [km/h])"},
    {"wrong_type_bool", {"run", "@wrong_type_bool.toml"}, "@wrong_type_bool.toml:2", "output.fields",
     "got an integer (1) (expected true or false)"},
    {"float_for_integer", {"run", "@float_for_integer.toml"}, "@float_for_integer.toml:2", "output.image_width_px",
     "got a float (1600.5) (expected an integer"},
    {"bad_choice", {"run", "@bad_choice.toml"}, "@bad_choice.toml:2", "weld.shape",
     "\"cosine\" is not an allowed value (expected one of \"standard\", \"csv\" or \"none\")"},
    {"unknown_section", {"run", "@unknown_section.toml"}, "@unknown_section.toml:4", "wheell",
     "unknown section (did you mean [wheel]?)"},
    {"section_not_table", {"run", "@section_not_table.toml"}, "@section_not_table.toml:1", "run",
     "got an integer (5) (expected the table [run])"},
    {"syntax_error", {"run", "@syntax_error.toml"}, "@syntax_error.toml:2", "TOML syntax error at column 13",
     "could not determine value type"},
    {"missing_case_file", {"run", "@no_such_case.toml"}, "@no_such_case.toml", "cannot read the case file",
     "No such file or directory (expected a readable TOML file)"},
    {"missing_csv", {"run", "@missing_csv.toml"}, "@missing_csv.toml:3", "weld.profile_csv",
     "cannot read " + kBad + "no_such_file.csv: No such file or directory"},
    {"csv_bad_number", {"run", "@csv_bad_number.toml"}, "@bad_number.csv:3", "weld.profile_csv",
     "cannot read \"0.0,0.2abc\" (expected 2 comma-separated numbers: x_m, z_mm)"},
    {"csv_not_increasing", {"run", "@csv_not_increasing.toml"}, "@not_increasing.csv:4", "weld.profile_csv",
     "x = 0.01 m does not increase after x = 0.02 m on line 3 (expected strictly increasing x)"},
    {"csv_step_at_end", {"run", "@csv_step_at_end.toml"}, "@step_at_end.csv:4", "weld.profile_csv",
     "the profile ends at z = 0.15 mm"},
    {"profile_in_mm", {"run", "@profile_in_mm.toml"}, "@profile_in_mm.csv:4", "wheel.profile",
     "(expected metres, not millimetres"},
    {"unused_key", {"run", "@unused_key.toml"}, "@unused_key.toml:3", "weld.short_wave_depth_mm",
     "is stated but it has no effect with weld.shape = \"none\""},
    {"crh380a_with_axle", {"run", "@crh380a_with_axle.toml"}, "@crh380a_with_axle.toml:3", "vehicle.axle_mass_kg",
     "is stated but it has no effect with vehicle.preset = \"crh380a\""},
    {"hardening_table_start", {"run", "@hardening_table_start.toml"}, "@hardening_table_start.toml:3",
     "materials.rail.hardening_table", "(expected the first row [0, yield_Pa] = [0, 8e8])"},
    {"foundation_without_stiffness", {"run", "@foundation_without_stiffness.toml"},
     "@foundation_without_stiffness.toml:2", "slab.bottom", "(expected foundation_stiffness_Pa_per_m > 0)"},
    {"steep_cant", {"run", "@steep_cant.toml"}, "@steep_cant.toml:2", "rail.inclination_denominator",
     "a cant of 1:5 (expected 0 (upright) or >= 10)"},
    {"wheel_no_room", {"run", "@wheel_no_room.toml"}, "@wheel_no_room.toml:2", "wheel.hub_bore_radius_m",
     "(expected hub_bore_radius_m + rim_thickness_m < rolling_radius_m)"},
    {"set_not_a_number", {"run", "@valid_demo_like.toml", "--set", "run.speed_kmh=abc"}, "--set run.speed_kmh=abc",
     "run.speed_kmh", "cannot read `abc` as a value (expected a number in (0, 600] [km/h])"},
    {"set_unknown_key", {"run", "@valid_demo_like.toml", "--set", "run.speedkmh=250"}, "--set run.speedkmh=250",
     "run.speedkmh", "unknown key (did you mean run.speed_kmh?)"},
    {"set_out_of_range", {"run", "@valid_demo_like.toml", "--set=contact.friction=-1"}, "--set contact.friction=-1",
     "contact.friction", "-1 is out of range (expected a number in [0, 1])"},
    {"set_conflict", {"run", "@valid_demo_like.toml", "--set", "run.start_x_m=1.5"}, "--set run.start_x_m=1.5",
     "run.start_x_m", "(expected start_x_m < end_x_m)"},
    {"set_bad_choice", {"run", "@valid_demo_like.toml", "--set", "weld.shape=cvs"}, "--set weld.shape=cvs",
     "weld.shape", "did you mean \"csv\"?"},
    {"sweep_unknown_key", {"sweep", "@sweep_unknown_key.toml"}, "@sweep_unknown_key.toml:6", "grid.weld.depth_mm",
     "unknown key (expected one of the [weld] keys:"},
    {"sweep_empty_grid", {"sweep", "@sweep_empty_grid.toml"}, "@sweep_empty_grid.toml", "grid",
     "empty grid (expected at least one \"section.key\" = [values] in [grid])"},
    {"sweep_empty_list", {"sweep", "@sweep_empty_list.toml"}, "@sweep_empty_list.toml:5", "grid.run.speed_kmh",
     "empty list (expected at least one value"},
    {"sweep_bad_run", {"sweep", "@sweep_bad_run.toml"}, "@sweep_bad_run.toml:5", "run.end_x_m",
     "(expected start_x_m < end_x_m) (run end_x_m=-0.8)"},
};

INSTANTIATE_TEST_SUITE_P(Cli, BadInputTest, testing::ValuesIn(kBadInputs),
                         [](const testing::TestParamInfo<BadInput>& i) { return std::string(i.param.name); });

// `run` and `mesh` are built: a valid case meshes (the run itself is tested in tests/run).
TEST(Cli, ValidCaseMeshes) {
  const fs::path scratch = fs::temp_directory_path() / "railweld_cli_valid";
  fs::remove_all(scratch);
  fs::create_directories(scratch);
  const fs::path out = scratch / "out";
  const Outcome r = run_railweld({"mesh", kBad + "valid_demo_like.toml", "--out", out.string(), "--quiet"}, scratch);
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_TRUE(fs::exists(out / "mesh.vtu"));
  EXPECT_TRUE(fs::exists(out / "mesh.json"));
  EXPECT_TRUE(fs::exists(out / "case.toml"));
  fs::remove_all(scratch);
}

TEST(Cli, UsageErrorsExitTwo) {
  const fs::path scratch = fs::temp_directory_path() / "railweld_cli_usage";
  fs::create_directories(scratch);
  const std::string good = kBad + "valid_demo_like.toml";
  const struct {
    std::vector<std::string> args;
    std::string fragment;
  } cases[] = {
      {{"run"}, "missing argument"},
      {{"run", good, "--thread", "2"}, "unknown option --thread (did you mean --threads?)"},
      {{"run", good, "--threads", "0"}, "--threads 0 is not a thread count"},
      {{"run", good, "--threads"}, "--threads needs a value"},
      {{"run", good, "--force", "--resume"}, "--force and --resume exclude each other"},
      {{"run", good, "--jobs", "2"}, "unknown option --jobs"},
      {{"sweep", good, "--jobs", "x"}, "--jobs x is not a job count"},
      {{"run", good, "--set", "speed"}, "--set speed: cannot read the override (expected --set section.key=value)"},
      {{"rn"}, "unknown command 'rn' (did you mean run?)"},
      {{"render", kBad + "no_such_dir"}, "is not a folder"},
      {{"run", good, "extra.toml"}, "unexpected argument extra.toml"},
  };
  for (const auto& c : cases) {
    const Outcome r = run_railweld(c.args, scratch);
    EXPECT_EQ(r.exit_code, 2) << c.fragment;
    ASSERT_FALSE(r.stderr_lines.empty()) << c.fragment;
    EXPECT_NE(r.stderr_lines[0].find(c.fragment), std::string::npos) << r.stderr_lines[0];
  }
  fs::remove_all(scratch);
}

TEST(Cli, EveryCommandHasItsHelp) {
  const fs::path scratch = fs::temp_directory_path() / "railweld_cli_help";
  fs::create_directories(scratch);
  for (const char* command : {"info", "keys", "check", "mesh", "run", "render", "sweep"}) {
    const fs::path out = scratch / "help.txt";
    const std::string cmd = quote(RAILWELD_BIN) + " " + command + " --help >" + quote(out.string());
    EXPECT_EQ(std::system(cmd.c_str()), 0) << command;
    std::ifstream in(out);
    std::stringstream text;
    text << in.rdbuf();
    EXPECT_EQ(text.str().rfind(std::string("usage: railweld ") + command, 0), 0u) << text.str();
  }
  fs::remove_all(scratch);
}

}  // namespace
