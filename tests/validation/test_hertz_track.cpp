// Hertz validation on the real wheel/rail model (issue 4, validation 1): the shipped case
// cases/validation/hertz.toml (a 1:40 cone wheel settled statically on the CN60 crown at
// mid-span, medium preset with 1 mm contact elements) against Hertz's elliptical solution
// computed here from the published radii (0.43 m rolling radius, CN60 crown R300, the
// cone's flat transverse section) and the case's steel, for the settled normal force.
// The patch measure is cases/contact_report/contact_patch.hpp (fitted Hertz ellipse).
//
// It runs only with RAILWELD_VALIDATION=1 (skipped otherwise): the static settling takes
// more than 1e4 explicit steps at the 1 mm elements' step, tens of minutes on 2 cores.
// On this branch it has not converged: the dynamic relaxation creeps (the Rayleigh
// estimate of omega stays several times the wheel's bounce frequency, so it is
// overdamped) and, on the 2.5 mm mesh, a wheel web-rim mode grows after ~1.1e4 steps.
// DISABLED_ConvergenceTable: the same figures at several contact sizes (wall times: measure them with bench/, not here);
// run with --gtest_also_run_disabled_tests --gtest_filter='*Convergence*'.
#include "cases/config/case_loader.hpp"
#include "cases/contact_report/contact_report.hpp"
#include "cases/run/settling.hpp"
#include "kernels/contact/hertz.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace rw {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
const std::string kCase = std::string(RAILWELD_SOURCE_DIR) + "/cases/validation/hertz.toml";

struct StaticRun {
  CaseConfig config;
  TrackModel model;
  SettleResult settle;
  ContactReport report;
  std::size_t elements = 0;
};

StaticRun run_static(const std::vector<Override>& overrides) {
  CaseLoad l = load_case(kCase, overrides);
  StaticRun r;
  if (!l.ok()) throw std::invalid_argument(l.errors.front());
  r.config = l.config;
  r.model = assemble_track_model(r.config);
  r.elements = r.model.mesh.element_count();
  std::size_t per_part[4] = {};
  for (mesh::Index part : r.model.mesh.part) ++per_part[part];
  std::printf("assembled: %zu elements (rail %zu, wheel %zu, slab %zu, weld %zu), %zu nodes\n", r.elements,
              per_part[0], per_part[1], per_part[2], per_part[3], r.model.mesh.node_count());
  r.settle = settle(r.model, r.config, [&](std::int64_t steps, double residual) {
    if (steps % 2000 == 0)
      std::printf("  settling: %lld steps, residual %.3g, hub dz %.4g mm, contact Fz %.4g kN\n",
                  static_cast<long long>(steps), residual,
                  (r.model.domain->nodes.z[r.model.hub_node] - r.model.domain->nodes.z0[r.model.hub_node]) * 1e3,
                  r.model.contact->output().normal_force[0][2] * 1e-3);
    std::fflush(stdout);
  });
  if (r.settle.converged) r.report = contact_report(r.model, r.config);  // throws when the patch is unresolved
  return r;
}

// Hertz from the published geometry, independent of the case's profile evaluation.
HertzContact published_hertz(const CaseConfig& c, double load) {
  const double r_roll = 0.43 * std::sqrt(1 + 1.0 / 1600);  // cone 1:40: normal-section radius r / cos(atan(1/40))
  return hertzContact({r_roll, kInf, c.materials.wheel.E_Pa, c.materials.wheel.poisson},
                      {kInf, 0.300, c.materials.rail.E_Pa, c.materials.rail.poisson}, load);
}

void print_row(const char* label, const StaticRun& r) {
  const ContactPatch& p = r.report.patch;
  const HertzContact h = published_hertz(r.config, p.force);
  const HertzSubsurfaceMax hv = hertzVonMisesMax(h, r.config.materials.rail.poisson);
  const auto pct = [](double v, double ref) { return 100 * (v / ref - 1); };
  std::printf(
      "%s h %.2f mm, %zu elements, settle %lld steps (%s) | F %.2f kN (Fz %.2f, static load %.2f) | "
      "a %.2f mm (Hertz %.2f, %+.1f%%) b %.2f (%.2f, %+.1f%%) | p_max %.0f MPa (Hertz %.0f, %+.1f%%; fit %.0f) | "
      "vm %.0f MPa at %.2f mm (Hertz %.0f at %.2f, %+.1f%%) | nodes %d, fitted %d, rms %.3f, spacing %.2f x %.2f mm, "
      "penetration %.1f um = %.1f%% of approach, eps_p %.2g\n",
      label, r.config.mesh.contact_size_m * 1e3, r.elements, static_cast<long long>(r.settle.steps),
      r.settle.converged ? "converged" : "NOT converged", p.force * 1e-3, p.vertical_force * 1e-3,
      r.model.static_load_N() * 1e-3, p.a * 1e3, h.semi_axis_x * 1e3, pct(p.a, h.semi_axis_x), p.b * 1e3,
      h.semi_axis_y * 1e3, pct(p.b, h.semi_axis_y), p.p_max * 1e-6, h.p0 * 1e-6, pct(p.p_max, h.p0), p.p0_fit * 1e-6,
      p.vm_max * 1e-6, p.vm_depth * 1e3, hv.von_mises * 1e-6, hv.depth * 1e3, pct(p.vm_max, hv.von_mises),
      p.nodes_in_contact, p.nodes_fitted, p.fit_rms, p.spacing_x * 1e3, p.spacing_v * 1e3, p.max_penetration * 1e6,
      100 * p.max_penetration / h.approach, p.plastic_strain_max);
}

// Tolerances (issue 4): force balance 0.5 %; semi-axes and peak pressure 10 %; the von
// Mises maximum 10 % in value and 0.5 mm in depth. With 1 mm elements the maximum is
// sampled at centroid rows 1 mm apart (0.5 mm from the true depth at worst) and the
// penalty layer lowers the peak pressure by about its share of the approach
// (kernels/contact/README.md: -3..-6 % at f = 3).
TEST(HertzTrack, ShippedCaseMatchesHertz) {
  if (!std::getenv("RAILWELD_VALIDATION"))
    GTEST_SKIP() << "set RAILWELD_VALIDATION=1: settling the 99k-element model takes more than 1e4 explicit "
                    "steps (tens of minutes on 2 cores), beyond the suite's budget";
  const StaticRun r = run_static({});
  ASSERT_TRUE(r.settle.converged) << "settling: " << r.settle.steps << " steps, residual " << r.settle.residual_ratio;
  print_row("hertz.toml", r);
  const ContactReport& rep = r.report;
  const ContactPatch& p = rep.patch;

  // The case's radii are the published ones: CN60 crown R300, a cone (flat across).
  EXPECT_NEAR(rep.radii.rail_crown, 0.300, 1e-6);
  EXPECT_EQ(rep.radii.wheel_transverse, kInf);
  EXPECT_NEAR(rep.radii.rail_contact_v, 0.0, 1e-4);  // a 1:40 cone on the 1:40 cant touches the crown centre
  EXPECT_NEAR(p.centre_v, rep.radii.rail_contact_v, 0.5e-3);
  EXPECT_NEAR(p.centre_x, r.config.run.start_x_m, 0.5e-3);

  // Force balance: the vertical contact force carries the load mass and the wheel.
  EXPECT_NEAR(p.vertical_force, r.model.static_load_N(), 5e-3 * r.model.static_load_N());
  // Elastic: Hertz's solution assumes it.
  EXPECT_EQ(p.plastic_strain_max, 0.0);

  const HertzContact h = published_hertz(r.config, p.force);
  const HertzSubsurfaceMax hv = hertzVonMisesMax(h, r.config.materials.rail.poisson);
  EXPECT_NEAR(p.a, h.semi_axis_x, 0.10 * h.semi_axis_x);
  EXPECT_NEAR(p.b, h.semi_axis_y, 0.10 * h.semi_axis_y);
  EXPECT_NEAR(p.p_max, h.p0, 0.10 * h.p0);
  EXPECT_NEAR(p.vm_max, hv.von_mises, 0.10 * hv.von_mises);
  EXPECT_NEAR(p.vm_depth, hv.depth, 0.5e-3);
  // The report's own Hertz figures are the same solution (its radii from the profiles).
  EXPECT_NEAR(rep.hertz.a_mm, h.semi_axis_x * 1e3, 1e-3 * rep.hertz.a_mm);
  EXPECT_NEAR(rep.hertz.p0_MPa, h.p0 * 1e-6, 1e-3 * rep.hertz.p0_MPa);
  std::printf("%s\n", contact_report_json(rep).c_str());
}

// Contact sizes from HERTZ_SIZES (comma-separated metres, default 0.0025,0.0015,0.001),
// extra overrides from HERTZ_SET ("key=value;key=value", --set syntax).
TEST(HertzTrack, DISABLED_ConvergenceTable) {
  std::vector<Override> extra;
  if (const char* e = std::getenv("HERTZ_SET")) {
    std::stringstream ss(e);
    for (std::string item; std::getline(ss, item, ';');) {
      Override o;
      const std::string err = parse_set_argument(item, o);
      ASSERT_TRUE(err.empty()) << err;
      extra.push_back(o);
    }
  }
  {
    const CaseLoad l = load_case(kCase);
    ASSERT_TRUE(l.ok());
    const HertzContact h = published_hertz(l.config, 68670.0);
    const HertzSubsurfaceMax hv = hertzVonMisesMax(h, l.config.materials.rail.poisson);
    std::printf("Hertz at 68.67 kN: a %.3f mm, b %.3f mm, p0 %.1f MPa, approach %.1f um, vm %.1f MPa at %.3f mm\n",
                h.semi_axis_x * 1e3, h.semi_axis_y * 1e3, h.p0 * 1e-6, h.approach * 1e6, hv.von_mises * 1e-6,
                hv.depth * 1e3);
  }
  const char* sizes = std::getenv("HERTZ_SIZES");
  std::stringstream ss(sizes ? sizes : "0.0025,0.0015,0.001");
  for (std::string h; std::getline(ss, h, ',');) {
    std::vector<Override> o = extra;
    o.push_back({"mesh.contact_size_m", h, "", {}});
    StaticRun r;
    try {
      r = run_static(o);
    } catch (const std::exception& e) {
      std::printf("h %s: %s\n", h.c_str(), e.what());
      continue;
    }
    if (!r.settle.converged) {
      std::printf("h %s: settling did not converge (%lld steps, residual %.3g)\n", h.c_str(),
                  static_cast<long long>(r.settle.steps), r.settle.residual_ratio);
      continue;
    }
    print_row("convergence", r);
  }
}

}  // namespace
}  // namespace rw
