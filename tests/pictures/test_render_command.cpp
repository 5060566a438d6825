// `railweld render` through the real binary on synthetic run folders: the
// files it writes, byte-identical re-renders, write_run_pictures' notes, and
// the one-line errors (exit 2) for bad folders, views, fields and positions.
#include "cases/pictures/run_pictures.hpp"
#include "tests/pictures/synthetic_run.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sys/wait.h>

namespace rw::pictures {
namespace {

namespace fs = std::filesystem;

struct Result {
  int code = -1;
  std::string out, err;
};

// Runs `ENV railweld ARGS` (ENV: VAR=value words, or empty).
Result railweld(const std::string& args, const std::string& env = "") {
  static const fs::path err = test::fresh_temp_dir("cli_stderr") / "stderr.txt";
  const std::string cmd = env + " " + std::string(RAILWELD_BIN) + " " + args + " 2>" + err.string();
  Result r;
  FILE* p = popen(cmd.c_str(), "r");
  std::array<char, 4096> buf;
  while (std::size_t n = std::fread(buf.data(), 1, buf.size(), p)) r.out.append(buf.data(), n);
  const int status = pclose(p);
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  std::ifstream in(err);
  r.err.assign(std::istreambuf_iterator<char>(in), {});
  return r;
}

test::SyntheticRun run_of(int frames, double x_end, bool animation) {
  test::SyntheticRun r;
  r.frames = frames;
  r.x_end = x_end;
  r.animation = animation;
  return r;
}

fs::path synthetic_dir(const std::string& name, const test::SyntheticRun& run = {}) {
  const fs::path d = test::fresh_temp_dir("cli_" + name);
  test::write_synthetic_run(d, test::make_small_track_mesh(), run);
  return d;
}

std::map<std::string, std::string> folder_bytes(const fs::path& dir) {
  std::map<std::string, std::string> m;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.is_regular_file()) {
      std::ifstream in(e.path(), std::ios::binary);
      m[fs::relative(e.path(), dir).string()].assign(std::istreambuf_iterator<char>(in), {});
    }
  return m;
}

TEST(RenderCommand, WritesTheSetAndReRendersIdentically) {
  const fs::path d = synthetic_dir("full");
  const Result first = railweld("render " + d.string() + " --quiet");
  ASSERT_EQ(first.code, 0) << first.err;
  const auto a = folder_bytes(d / "images");
  std::vector<std::string> names;
  for (const auto& [name, bytes] : a) names.push_back(name);
  std::vector<std::string> expected;
  for (int k = 0; k < 9; ++k) expected.push_back("animation/von_mises_contact_000" + std::to_string(k) + ".png");
  expected.push_back("animation/von_mises_contact.gif");
  for (const char* n : {"force.png", "von_mises_contact_after.png", "von_mises_contact_before.png",
                        "von_mises_contact_weld.png", "von_mises_overview_after.png", "von_mises_overview_before.png",
                        "von_mises_overview_weld.png", "von_mises_section_after.png", "von_mises_section_before.png",
                        "von_mises_section_weld.png", "von_mises_weld_after.png"})
    expected.emplace_back(n);
  std::sort(expected.begin(), expected.end());
  if (std::find(names.begin(), names.end(), "animation/von_mises_contact.mp4") != names.end())
    expected.insert(std::find(expected.begin(), expected.end(), "animation/von_mises_contact.gif") + 1,
                    "animation/von_mises_contact.mp4");
  EXPECT_EQ(names, expected);
  EXPECT_TRUE(first.out.empty());  // --quiet

  const Result second = railweld("render " + d.string());
  ASSERT_EQ(second.code, 0) << second.err;
  const auto b = folder_bytes(d / "images");
  for (const auto& [name, bytes] : a)
    if (name.find(".mp4") == std::string::npos) {
      EXPECT_TRUE(b.at(name) == bytes) << name << " differs on re-render";
    }
  EXPECT_NE(second.out.find("von_mises_section_weld.png\n"), std::string::npos) << second.out;

  // One llvmpipe thread instead of the default: the same bytes.
  const fs::path one = test::fresh_temp_dir("cli_full_one_thread");
  const Result third = railweld("render " + d.string() + " --view section --out " + one.string() + " --quiet", "LP_NUM_THREADS=1");
  ASSERT_EQ(third.code, 0) << third.err;
  const auto c = folder_bytes(one);
  ASSERT_EQ(c.size(), 3u);
  for (const auto& [name, bytes] : c) EXPECT_TRUE(a.at(name) == bytes) << name << " differs with LP_NUM_THREADS=1";
}

TEST(RenderCommand, StaticRunHasOneInstant) {
  test::SyntheticRun s;
  s.frames = 1;
  s.static_run = true;
  const fs::path d = synthetic_dir("static", s);
  const PicturesResult r = write_run_pictures(d, std::nullopt);
  std::vector<std::string> names;
  for (const auto& f : r.files) names.push_back(f.filename().string());
  EXPECT_EQ(names, (std::vector<std::string>{"von_mises_overview_static.png", "von_mises_contact_static.png",
                                             "von_mises_section_static.png", "force.png"}));
  EXPECT_TRUE(r.notes.empty());
}

TEST(RenderCommand, OneViewFieldAndPosition) {
  const fs::path d = synthetic_dir("one", run_of(9, 0.2, false));
  const fs::path out = test::fresh_temp_dir("cli_one_out") / "images";
  const Result r = railweld("render " + d.string() + " --out " + out.string() +
                            " --view section --field plastic_strain --at x=0.12");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.out, (out / "plastic_strain_section_x+0.120.png").string() + "\n");
  EXPECT_TRUE(fs::exists(out / "plastic_strain_section_x+0.120.png"));
  EXPECT_FALSE(fs::exists(d / "images"));
}

TEST(RenderCommand, InstantsOutsideTheSavedRangeAreNotedAndSkipped) {
  const fs::path d = synthetic_dir("range", run_of(5, 0.0, false));
  // The case's instants are -0.1, 0 and 0.15: "after" lies beyond the last field output (x = 0).
  PictureRequest overview;
  overview.product = Product::kView;
  overview.view = View::kOverview;
  const PicturesResult r = write_run_pictures(d, std::nullopt, overview);
  ASSERT_EQ(r.notes.size(), 1u);
  EXPECT_EQ(r.notes[0], "output.image_after_x_m = 0.15 m is outside the saved field outputs (x in [-0.2, 0] m): no "
                        "\"after\" pictures");
  ASSERT_EQ(r.files.size(), 2u);
  EXPECT_EQ(r.files[1].filename(), "von_mises_overview_weld.png");
}

TEST(RenderCommand, RunWithoutFieldsGetsTheForcePlot) {
  const test::SyntheticRun run = run_of(3, 0.2, false);
  const fs::path d = synthetic_dir("no_fields", run);
  fs::remove(d / "fields.pvd");
  fs::remove_all(d / "fields");
  CaseConfig c = test::synthetic_case(run);
  c.output.fields = false;  // what the run driver passes
  const PicturesResult r = write_run_pictures(d, c);
  ASSERT_EQ(r.files.size(), 1u);
  EXPECT_EQ(r.files[0].filename(), "force.png");
  EXPECT_EQ(r.notes, (std::vector<std::string>{"output.fields = false: no field outputs, only the force plot"}));
}

TEST(RenderCommand, BadInputIsOneLineAndExitTwo) {
  const fs::path d = synthetic_dir("errors", run_of(3, 0.2, false));
  const fs::path none = test::fresh_temp_dir("cli_none") / "no_such_run";
  const std::map<std::string, std::string> cases{
      {"render " + none.string(),
       "railweld render: " + none.string() + " is not a folder (expected the --out folder of a run)\n"},
      {"render " + d.string() + " --view sectoin",
       "railweld render: unknown view \"sectoin\" (did you mean section?)\n"},
      {"render " + d.string() + " --view top",
       "railweld render: unknown view \"top\" (expected one of overview, contact, section, weld, custom, animation, "
       "force)\n"},
      {"render " + d.string() + " --field von_mise",
       "railweld render: unknown field \"von_mise\" (did you mean von_mises?)\n"},
      {"render " + d.string() + " --at x=2.5",
       "railweld render: --at x=2.5: outside the saved field outputs, x in [-0.2, 0.2] m\n"},
      {"render " + d.string() + " --at 0.1",
       "railweld render: --at 0.1 is not a wheel position (expected x=X in metres from the weld, e.g. --at x=0.05)\n"},
  };
  for (const auto& [args, message] : cases) {
    const Result r = railweld(args);
    EXPECT_EQ(r.code, 2) << args;
    EXPECT_EQ(r.err, message) << args;
  }
  fs::remove(d / "fields.pvd");
  const Result r = railweld("render " + d.string());
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.err, "railweld render: " + d.string() +
                       ": incomplete run folder, missing fields.pvd (expected the output of `railweld run` with "
                       "output.fields = true)\n");
  EXPECT_FALSE(fs::exists(d / "images"));
}

}  // namespace
}  // namespace rw::pictures
