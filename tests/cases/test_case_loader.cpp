// The case loader: overrides and their precedence, bare-word strings,
// presets, did-you-mean, CSV inputs, error collection and order.
#include "cases/config/case_loader.hpp"
#include "cases/config/suggest.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

namespace {

namespace fs = std::filesystem;

rw::Override set(const std::string& arg) {
  rw::Override o;
  EXPECT_EQ(rw::parse_set_argument(arg, o), "") << arg;
  return o;
}

rw::CaseLoad load(const std::string& toml, const std::vector<rw::Override>& overrides = {}) {
  return rw::load_case_text(toml, "t.toml", "", overrides);
}

std::string all_errors(const rw::CaseLoad& l) {
  std::string s;
  for (const std::string& e : l.errors) s += e + "\n";
  return s;
}

// A scratch folder with files, removed at the end of the test.
struct Scratch {
  fs::path dir;
  explicit Scratch(const std::string& name) : dir(fs::temp_directory_path() / ("railweld_" + name)) {
    fs::remove_all(dir);
    fs::create_directories(dir);
  }
  ~Scratch() { fs::remove_all(dir); }
  fs::path write(const std::string& name, const std::string& text) const {
    std::ofstream(dir / name) << text;
    return dir / name;
  }
};

TEST(CaseLoader, SetAppliesAfterTheFileAndTheLastOneWins) {
  const auto l = load("[run]\nspeed_kmh = 300\n", {set("run.speed_kmh=250"), set("run.speed_kmh = 280.5")});
  ASSERT_TRUE(l.ok()) << all_errors(l);
  EXPECT_EQ(l.config.run.speed_kmh, 280.5);
  const auto file_only = load("[run]\nspeed_kmh = 300\n");
  EXPECT_EQ(file_only.config.run.speed_kmh, 300.0);
}

TEST(CaseLoader, StringKeysTakeBareWordsQuotedStringsAndAnyCase) {
  for (const char* arg : {"weld.shape=none", "weld.shape=\"none\"", "weld.shape='none'", "weld.shape=NONE"}) {
    const auto l = load("", {set(arg)});
    ASSERT_TRUE(l.ok()) << arg << ": " << all_errors(l);
    EXPECT_EQ(l.config.weld.shape, rw::WeldShape::kNone) << arg;
  }
  const auto named = load("", {set("case.name=330 km/h demo")});
  EXPECT_EQ(named.config.case_info.name, "330 km/h demo");
  const auto profile = load("[wheel]\nprofile = \"s1002\"\n");
  EXPECT_EQ(profile.config.wheel.profile.name, "S1002");
}

TEST(CaseLoader, SetErrorsNameTheOverride) {
  const auto l = load("", {set("run.speed_kmh=fast"), set("output.fields=yes"), set("contact.frcition=0.2")});
  ASSERT_EQ(l.errors.size(), 3u) << all_errors(l);
  EXPECT_EQ(l.errors[0],
            "--set run.speed_kmh=fast: run.speed_kmh: cannot read `fast` as a value (expected a number in (0, 600] "
            "[km/h])");
  EXPECT_EQ(l.errors[1],
            "--set output.fields=yes: output.fields: cannot read `yes` as a value (expected true or false)");
  EXPECT_EQ(l.errors[2], "--set contact.frcition=0.2: contact.frcition: unknown key (did you mean contact.friction?)");
  rw::Override o;
  EXPECT_NE(rw::parse_set_argument("=3", o), "");
  EXPECT_NE(rw::parse_set_argument("run.speed_kmh", o), "");
}

TEST(CaseLoader, SetValueMustBeOneValue) {
  const auto l = load("", {set("run.speed_kmh=300\nrun.end_x_m = 2")});
  ASSERT_EQ(l.errors.size(), 1u) << all_errors(l);
  EXPECT_NE(l.errors[0].find("cannot read"), std::string::npos);
}

TEST(CaseLoader, MeshSizesFollowThePresetUnlessStated) {
  const auto paper = load("", {set("mesh.preset=paper")});
  EXPECT_EQ(paper.config.mesh.contact_size_m, 1.5e-3);
  EXPECT_EQ(paper.config.mesh.coarse_size_m, rw::mesh_preset_sizes(rw::MeshPreset::kPaper).coarse_size_m);
  const auto stated = load("[mesh]\ncontact_size_m = 2e-3\n", {set("mesh.preset=paper")});
  EXPECT_EQ(stated.config.mesh.contact_size_m, 2e-3);
  EXPECT_EQ(stated.config.mesh.coarse_size_m, rw::mesh_preset_sizes(rw::MeshPreset::kPaper).coarse_size_m);
}

TEST(CaseLoader, DidYouMean) {
  EXPECT_EQ(rw::edit_distance("kitten", "sitting"), 3u);
  EXPECT_EQ(rw::edit_distance("E_pa", "e_PA"), 0u);
  const struct {
    const char* toml;
    const char* suggestion;
  } cases[] = {
      {"[run]\nspeed_kmhh = 3\n", "run.speed_kmh"},           // a typo
      {"[run]\nspeed = 3\n", "run.speed_kmh"},                // the unit suffix left off
      {"[run]\nload_mass_kg = 3\n", "vehicle.load_mass_kg"},  // the right key in the wrong section
      {"[materials.rail]\ne_pa = 3\n", "materials.rail.E_Pa"},  // the case of a letter
      {"[weld]\nshort_depth_mm = 3\n", "weld.short_wave_depth_mm"},
  };
  for (const auto& c : cases) {
    const auto l = load(c.toml);
    ASSERT_EQ(l.errors.size(), 1u) << c.toml;
    EXPECT_NE(l.errors[0].find(std::string("(did you mean ") + c.suggestion + "?)"), std::string::npos) << l.errors[0];
  }
  const auto far = load("[run]\nzzz = 3\n");
  ASSERT_EQ(far.errors.size(), 1u);
  EXPECT_NE(far.errors[0].find("expected one of the [run] keys: mode, speed_kmh"), std::string::npos) << far.errors[0];
}

TEST(CaseLoader, CollectsAllErrorsInLineOrder) {
  const auto l = load("[run]\nspeed_kmh = -1\nend_x_m = \"x\"\n[contact]\nfriction = 2\n[weld]\nshape = \"x\"\n",
                      {set("vehicle.load_mass_kg=0")});
  ASSERT_EQ(l.errors.size(), 5u) << all_errors(l);
  EXPECT_EQ(l.errors[0].rfind("t.toml:2: run.speed_kmh: ", 0), 0u);
  EXPECT_EQ(l.errors[1].rfind("t.toml:3: run.end_x_m: ", 0), 0u);
  EXPECT_EQ(l.errors[2].rfind("t.toml:5: contact.friction: ", 0), 0u);
  EXPECT_EQ(l.errors[3].rfind("t.toml:7: weld.shape: ", 0), 0u);
  EXPECT_EQ(l.errors[4].rfind("--set vehicle.load_mass_kg=0: vehicle.load_mass_kg: ", 0), 0u);
}

TEST(CaseLoader, RulesBetweenKeysSkipKeysThatAreInvalidThemselves) {
  // end_x_m is not a number: no "start before end" error on top of the type error.
  const auto l = load("[run]\nstart_x_m = 1.0\nend_x_m = \"far\"\n");
  ASSERT_EQ(l.errors.size(), 1u) << all_errors(l);
}

TEST(CaseLoader, StatedKeysAreListedInSchemaOrder) {
  const auto l = load("[run]\nspeed_kmh = 300\n[case]\nname = \"a\"\n", {set("weld.short_wave_depth_mm=0.3")});
  EXPECT_EQ(l.stated_keys, (std::vector<std::string>{"case.name", "weld.short_wave_depth_mm", "run.speed_kmh"}));
}

TEST(CaseLoader, DottedKeysAndInlineTablesAreTheSameKeys) {
  const auto l = load("run.speed_kmh = 250\nweld = { shape = \"none\" }\n");
  ASSERT_TRUE(l.ok()) << all_errors(l);
  EXPECT_EQ(l.config.run.speed_kmh, 250.0);
  EXPECT_EQ(l.config.weld.shape, rw::WeldShape::kNone);
}

TEST(CaseLoader, HardeningTableIsReadAndChecked) {
  const auto ok = load("[materials.wheel]\nhardening = \"table\"\nhardening_table = [[0, 8e8], [0.02, 9e8], [0.1, 9.5e8]]\n");
  ASSERT_TRUE(ok.ok()) << all_errors(ok);
  ASSERT_EQ(ok.config.materials.wheel.hardening_table.size(), 3u);
  EXPECT_EQ(ok.config.materials.wheel.hardening_table[1].plastic_strain, 0.02);
  EXPECT_EQ(ok.config.materials.wheel.hardening_table[2].flow_stress_Pa, 9.5e8);
  const auto bad = load("[materials.wheel]\nhardening = \"table\"\nhardening_table = [[0, 8e8], [0, 9e8]]\n");
  ASSERT_EQ(bad.errors.size(), 1u) << all_errors(bad);
  EXPECT_NE(bad.errors[0].find("does not increase"), std::string::npos) << bad.errors[0];
  const auto shape = load("[materials.wheel]\nhardening = \"table\"\nhardening_table = [0, 8e8]\n");
  ASSERT_EQ(shape.errors.size(), 1u) << all_errors(shape);
  EXPECT_NE(shape.errors[0].find("row 1 is an integer (0)"), std::string::npos) << shape.errors[0];
}

TEST(CaseLoader, WeldCsvIsReadRelativeToTheCaseFile) {
  Scratch s("loader_csv");
  fs::create_directories(s.dir / "sub");
  s.write("sub/w.csv", "# comment\nx_m, z_mm\n-0.1, 0\n\n-0.02, 0.1\n0.0, 0.25\n0.02, 0.1\n0.1, 0.0\n");
  const fs::path cas = s.write("sub/c.toml", "[weld]\nshape = \"csv\"\nprofile_csv = \"w.csv\"\n");
  const auto l = rw::load_case(cas);
  ASSERT_TRUE(l.ok()) << all_errors(l);
  ASSERT_EQ(l.config.weld.profile_points.size(), 5u);
  EXPECT_EQ(l.config.weld.profile_points[2].x_m, 0.0);
  EXPECT_EQ(l.config.weld.profile_points[2].z_mm, 0.25);
  EXPECT_TRUE(fs::path(l.config.weld.profile_csv).is_absolute());
  EXPECT_TRUE(fs::equivalent(l.config.weld.profile_csv, s.dir / "sub/w.csv"));
}

TEST(CaseLoader, CsvErrorsGiveTheCsvLine) {
  Scratch s("loader_csv_errors");
  const fs::path csv = s.write("p.csv", "y_m,z_m\n0,0\n0.01;0.002\n0.02,0.004,9\n0.03,nan\n0.04,0.01\n");
  const fs::path cas = s.write("c.toml", "[rail]\nprofile = \"p.csv\"\n");
  const auto l = rw::load_case(cas);
  ASSERT_EQ(l.errors.size(), 3u) << all_errors(l);
  const std::string shown = (s.dir / "p.csv").lexically_normal().string();
  EXPECT_EQ(l.errors[0].rfind(shown + ":3: rail.profile: cannot read \"0.01;0.002\"", 0), 0u) << l.errors[0];
  EXPECT_EQ(l.errors[1].rfind(shown + ":4: rail.profile: ", 0), 0u) << l.errors[1];
  EXPECT_EQ(l.errors[2].rfind(shown + ":5: rail.profile: ", 0), 0u) << l.errors[2];
  s.write("few.csv", "0,0\n0.01,0\n");
  const auto few = rw::load_case(s.write("f.toml", "[wheel]\nprofile = \"few.csv\"\n"));
  ASSERT_EQ(few.errors.size(), 1u) << all_errors(few);
  EXPECT_NE(few.errors[0].find("2 points (expected at least 3"), std::string::npos) << few.errors[0];
  s.write("flat.csv", "-0.1,0\n0,0\n0.1,0\n");
  const auto flat = rw::load_case(s.write("g.toml", "[weld]\nshape = \"csv\"\nprofile_csv = \"flat.csv\"\n"));
  ASSERT_EQ(flat.errors.size(), 1u) << all_errors(flat);
  EXPECT_NE(flat.errors[0].find("every z is 0"), std::string::npos) << flat.errors[0];
  fs::create_directories(s.dir / "d.csv");
  const auto dir = rw::load_case(s.write("h.toml", "[wheel]\nprofile = \"d.csv\"\n"));
  ASSERT_EQ(dir.errors.size(), 1u) << all_errors(dir);
  EXPECT_NE(dir.errors[0].find("it is a directory"), std::string::npos) << dir.errors[0];
}

TEST(CaseLoader, ProfileMustBeBuiltInOrCsv) {
  const auto l = load("[rail]\nprofile = \"UIC61\"\n");
  ASSERT_EQ(l.errors.size(), 1u);
  EXPECT_EQ(l.errors[0],
            "t.toml:2: rail.profile: unknown profile \"UIC61\" (expected \"CN60\" or a path to a .csv file "
            "of (y_m, z_m) points)");
}

TEST(CaseLoader, ProfilesNotFoundInPublicSourcesSaySo) {
  const auto lma = load("[wheel]\nprofile = \"lma\"\n");
  ASSERT_EQ(lma.errors.size(), 1u);
  EXPECT_EQ(lma.errors[0],
            "t.toml:2: wheel.profile: \"LMA\" is not available: the LMA tread (TB/T 449) was not found in any public "
            "source (expected \"S1002\" or a path to a .csv file of (y_m, z_m) points)");
  const auto uic = load("[rail]\nprofile = \"UIC60\"\n");
  ASSERT_EQ(uic.errors.size(), 1u);
  EXPECT_NE(uic.errors[0].find("\"UIC60\" is not available"), std::string::npos) << uic.errors[0];
}

TEST(CaseLoader, CsvShapeNeedsAFile) {
  const auto l = load("[weld]\nshape = \"csv\"\n");
  ASSERT_EQ(l.errors.size(), 1u);
  EXPECT_EQ(l.errors[0], "t.toml:2: weld.shape: shape = \"csv\" needs a profile (expected weld.profile_csv = \"FILE.csv\")");
}

TEST(CaseLoader, StaticModeIgnoresNoStatedKeySilently) {
  EXPECT_TRUE(load("[run]\nmode = \"static\"\nstart_x_m = 0.0\n").ok());
  const auto l = load("[run]\nmode = \"static\"\nspeed_kmh = 300\n");
  ASSERT_EQ(l.errors.size(), 1u);
  EXPECT_NE(l.errors[0].find("run.speed_kmh: is stated but it has no effect with run.mode = \"static\""),
            std::string::npos)
      << l.errors[0];
}

TEST(CaseLoader, StatedKeyMadeIneffectiveByALaterOverrideIsANote) {
  // demo.toml states the weld depth; --set weld.shape=none (later) makes it ineffective: a note, not an error.
  const auto l = load("[weld]\nshort_wave_depth_mm = 0.22\n", {set("weld.shape=none")});
  ASSERT_TRUE(l.ok()) << all_errors(l);
  ASSERT_EQ(l.notes.size(), 1u);
  EXPECT_EQ(l.notes[0],
            "t.toml:2: weld.short_wave_depth_mm: note: it has no effect with weld.shape = \"none\" (--set "
            "weld.shape=none)");
  // Stated together with the setting that disables it, in the same source: an error.
  const auto same = load("", {set("weld.shape=none"), set("weld.short_wave_depth_mm=0.3")});
  ASSERT_EQ(same.errors.size(), 1u);
  EXPECT_NE(same.errors[0].find("is stated but it has no effect"), std::string::npos) << same.errors[0];
}

TEST(CaseLoader, MissingCaseFile) {
  const auto l = rw::load_case("/nonexistent/dir/case.toml");
  ASSERT_EQ(l.errors.size(), 1u);
  EXPECT_EQ(l.errors[0],
            "/nonexistent/dir/case.toml: cannot read the case file: No such file or directory (expected a readable TOML "
            "file)");
}

}  // namespace
