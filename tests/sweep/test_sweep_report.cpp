// The sweep's results on hand-made run folders (3 speeds x 3 depths with a
// known F_max law): sweep.csv, fit.json, report.md / report.html contents and
// the pictures (size, not blank, and changed by a changed run).
#include "cases/pictures/json_reader.hpp"
#include "cases/sweep/sweep_report.hpp"
#include "render/png_io.hpp"
#include "tests/sweep/synthetic_sweep.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

namespace rw::sweep {
namespace {

namespace fs = std::filesystem;
using test::SyntheticRun;

std::string read(const fs::path& f) {
  std::ifstream in(f, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

double law(double d, double v) { return 40 + 100 * d + 0.2 * v + 0.5 * d * v; }

struct Fixture {
  fs::path dir;
  test::SweepFixture f;
  Font font = Font::load_default();

  // Every run complete with F_max = law(D, V); contact lost at 400 km/h, 0.3 mm; run 1 left incomplete.
  explicit Fixture(const std::string& name) : dir(test::scratch_dir(name)) {
    f = test::make_sweep(dir, {200, 300, 400}, {0.1, 0.2, 0.3}, "\n[fit]\nmin_speed_kmh = 200\n");
    for (const PlannedRun& p : f.plan) test::write_run_folder(p, synthetic(p));
  }
  ~Fixture() { fs::remove_all(dir); }

  SyntheticRun synthetic(const PlannedRun& p) const {
    SyntheticRun r;
    r.case_hash = p.case_hash;
    r.speed_kmh = p.speed_kmh;
    r.depth_mm = p.weld_depth_mm;
    r.max_kN = law(p.weld_depth_mm, p.speed_kmh);
    r.p2_kN = 0.8 * r.max_kN;
    r.contact_lost = p.speed_kmh == 400 && p.weld_depth_mm == 0.3;
    r.loss_length_m = r.contact_lost ? 0.0032 : 0.0;
    r.min_kN = r.contact_lost ? 0.0 : 60 - p.speed_kmh / 10;
    return r;
  }
};

TEST(SweepReport, TablesFitAndRecommendation) {
  Fixture x("report");
  const SweepResults r = write_sweep_results(x.f.sweep, x.f.plan, x.f.out, x.font);

  // sweep.csv: header with units, one row per run.
  const std::string csv = read(x.f.out / kSweepCsv);
  EXPECT_EQ(csv.rfind("run_id,status,speed_kmh,weld_depth_mm,static_load_kN,P1_kN,P1_x_m,P2_kN,P2_x_m,Fmax_kN,"
                      "Fmax_x_m,Fmin_kN,Fmin_x_m,contact_lost,contact_loss_length_m,contact_loss_first_x_m,"
                      "vm_before_MPa,vm_before_body,vm_before_x_m,vm_before_depth_mm,",
                      0),
            0u)
      << csv.substr(0, 300);
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 10);
  EXPECT_NE(csv.find("speed_kmh=400__short_wave_depth_mm=0.3,complete,400,0.3,72.1,"), std::string::npos);
  EXPECT_NE(csv.find(",yes,0.0032,0.05,300,rail,-0.2,4.1,420,weld,0.01,3.5,"), std::string::npos);

  // fit.json: the law recovered from exact data, over all 9 runs (min speed 200).
  const pictures::JsonValue fit = pictures::read_json_file(x.f.out / kFitJson);
  const auto& fits = *std::get<std::shared_ptr<pictures::JsonArray>>(fit.at_path("fits")->v);
  ASSERT_EQ(fits.size(), 2u);
  EXPECT_EQ(*fits[0].at_path("runs")->number(), 9.0);
  EXPECT_NEAR(*fits[0].at_path("coefficients.a_kN")->number(), 40.0, 1e-9);
  EXPECT_NEAR(*fits[0].at_path("coefficients.d_kN_per_mm_kmh")->number(), 0.5, 1e-12);
  EXPECT_NEAR(*fits[1].at_path("coefficients.d_kN_per_mm_kmh")->number(), 0.4, 1e-12);  // P2 = 0.8 F_max

  // report.md: the recommendation (the 400 km/h runs are in no default band; F_max(0.3, 200) =
  // 40 + 30 + 40 + 30 = 140 kN), the law, contact loss.
  const std::string md = read(x.f.out / kReportMd);
  EXPECT_NE(md.find("# Sweep sweep.toml"), std::string::npos);
  EXPECT_NE(md.find("200–250 km/h: every grid depth qualifies: up to δ2 = 0.3 mm the wheel keeps contact and the "
                    "peak force stays below 170 kN (highest peak 140.0 kN, at 200 km/h)"),
            std::string::npos)
      << md;
  // 250-350 km/h: 300 km/h only; F_max(0.3, 300) = 40 + 30 + 60 + 45 = 175 kN > 170.
  EXPECT_NE(md.find("250–350 km/h: grind welds whose short-wave bump δ2 exceeds 0.2 mm"), std::string::npos) << md;
  EXPECT_NE(md.find("the peak force reaches 175.0 kN at 300 km/h (limit 170 kN)"), std::string::npos) << md;
  EXPECT_NE(md.find("F_max = 40 +100 D +0.2 V +0.5 D V  (kN; D in mm, V in km/h), R = 1.0000, 9 runs"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("P2 = 32 +80 D +0.16 V +0.4 D V"), std::string::npos) << md;
  EXPECT_NE(md.find("speed_kmh=400__short_wave_depth_mm=0.3 (V = 400 km/h, δ2 = 0.3 mm): lost over 3.2 mm, first at "
                    "x = +0.050 m"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("| speed_kmh=200__short_wave_depth_mm=0.1 | 200 | 0.1 | complete | 100.0 (+0.010) |"),
            std::string::npos)
      << md;
  for (const SweepPicture& p : r.pictures.written)
    EXPECT_NE(md.find("](images/" + p.file + ")"), std::string::npos) << p.file;
  EXPECT_TRUE(r.pictures.notes.empty()) << r.pictures.notes.front();

  // report.html: self-contained.
  const std::string html = read(x.f.out / kReportHtml);
  EXPECT_NE(html.find("<img alt="), std::string::npos);
  EXPECT_EQ(html.find("src=\"images/"), std::string::npos);
  std::size_t embedded = 0;
  for (std::size_t at = html.find("data:image/png;base64,"); at != std::string::npos;
       at = html.find("data:image/png;base64,", at + 1))
    ++embedded;
  EXPECT_EQ(embedded, r.pictures.written.size());
}

TEST(SweepReport, IncompleteRunsAreListedAndLeftOut) {
  Fixture x("incomplete");
  SyntheticRun broken = x.synthetic(x.f.plan[4]);
  broken.status = "failed";
  test::write_run_folder(x.f.plan[4], broken);
  fs::remove(x.f.plan[0].dir / "summary.json");
  const SweepResults r = write_sweep_results(x.f.sweep, x.f.plan, x.f.out, x.font);
  EXPECT_EQ(r.fmax.points.size(), 7u);
  const std::string md = read(x.f.out / kReportMd);
  EXPECT_NE(md.find("9 runs, 7 complete"), std::string::npos);
  EXPECT_NE(md.find("- speed_kmh=300__short_wave_depth_mm=0.2: " + (x.f.plan[4].dir / "summary.json").string() +
                    ": status failed: stopped"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("no summary (the run did not finish)"), std::string::npos);
  // The (D, V) grid has holes: no contour map, said so.
  ASSERT_FALSE(r.pictures.notes.empty());
  EXPECT_NE(r.pictures.notes[0].find("F_max contour map: left out"), std::string::npos) << r.pictures.notes[0];
  EXPECT_NE(md.find("F_max contour map: left out"), std::string::npos);
}

TEST(SweepReport, PicturesHaveTheirSizeAndFollowTheData) {
  Fixture x("pictures");
  const SweepResults r = write_sweep_results(x.f.sweep, x.f.plan, x.f.out, x.font);
  const std::vector<std::string> expected = {
      "force_depth_0.1mm.png", "force_depth_0.2mm.png", "force_depth_0.3mm.png", "force_speed_200kmh.png",
      "force_speed_300kmh.png", "force_speed_400kmh.png", "min_force_vs_speed.png", "fmax_contour.png",
      "fmax_surface.png"};
  std::vector<std::string> written;
  for (const SweepPicture& p : r.pictures.written) written.push_back(p.file);
  EXPECT_EQ(written, expected);
  const fs::path images = x.f.out / "images";
  std::map<std::string, std::string> before;
  for (const std::string& name : expected) {
    const Image im = read_png((images / name).string());
    EXPECT_EQ(im.width, kSweepPlotWidth) << name;
    EXPECT_EQ(im.height, kSweepPlotHeight) << name;
    std::size_t non_white = 0;
    for (std::size_t i = 0; i < im.pixels.size(); i += 3)
      non_white += im.pixels[i] != 255 || im.pixels[i + 1] != 255 || im.pixels[i + 2] != 255;
    EXPECT_GT(non_white, im.pixels.size() / 3 / 50) << name << ": almost blank";
    before[name] = read(images / name);
  }
  // One run (300 km/h, 0.2 mm) peaks higher: exactly the pictures that show it change.
  SyntheticRun changed = x.synthetic(x.f.plan[4]);
  changed.max_kN += 30;
  test::write_run_folder(x.f.plan[4], changed);
  write_sweep_results(x.f.sweep, x.f.plan, x.f.out, x.font);
  for (const std::string& name : expected) {
    const bool shows_it = name == "force_depth_0.2mm.png" || name == "force_speed_300kmh.png" ||
                          name == "fmax_contour.png" || name == "fmax_surface.png";
    EXPECT_EQ(read(images / name) != before[name], shows_it) << name;
  }
}

}  // namespace
}  // namespace rw::sweep
