// Static settling of the coarse demo track (run.mode = "static", no weld, wheel at
// rest at x = -0.5 m): the wheel load against the weight carried, and the rail
// deflection under the wheel against a beam on discrete elastic supports.
// Cost (justified: the only test of the static state): the dynamic relaxation of the
// 21k-element model takes some 10-20 thousand steps, the slowest mode being the wheel
// bouncing on the track (~80 Hz) at the element step: about a minute on two idle
// cores, many minutes on a loaded machine.
#include "beam_reference.hpp"

#include "cases/assembly/track_model.hpp"
#include "cases/config/case_loader.hpp"
#include "cases/run/settling.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace {

rw::CaseConfig static_case() {
  const rw::CaseLoad l = rw::load_case_text(
      "[weld]\nshape = \"none\"\n[rail]\nlength_m = 3.9\n[run]\nmode = \"static\"\nstart_x_m = -0.5\nsettle_tolerance = 0.004\n"
      "[mesh]\npreset = \"coarse\"\ncontact_size_m = 0.007\ncoarse_size_m = 0.06\n"
      "[output]\nimages = false\n[solver]\nsettle_max_steps = 30000\n",
      "static.toml", RAILWELD_SOURCE_DIR);
  EXPECT_TRUE(l.ok()) << (l.errors.empty() ? "" : l.errors.front());
  return l.config;
}

class Settled : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    config_ = new rw::CaseConfig(static_case());
    model_ = new rw::TrackModel(rw::assemble_track_model(*config_));
    result_ = new rw::SettleResult(rw::settle(*model_, *config_));
  }
  static void TearDownTestSuite() {
    delete result_;
    delete model_;
    delete config_;
  }
  static rw::CaseConfig* config_;
  static rw::TrackModel* model_;
  static rw::SettleResult* result_;
};
rw::CaseConfig* Settled::config_ = nullptr;
rw::TrackModel* Settled::model_ = nullptr;
rw::SettleResult* Settled::result_ = nullptr;

TEST_F(Settled, Converges) {
  EXPECT_TRUE(result_->converged) << "steps " << result_->steps << " residual " << result_->residual_ratio;
  EXPECT_TRUE(result_->failure.ok()) << result_->failure.describe();
}

// Vertical equilibrium of the wheel: the contact force carries the load mass and
// the unsprung mass, W = (m_load + m_wheel + m_axle) g, independently of the model.
// 0.5 %: the settling tolerance (run.settle_tolerance = 4e-3 of W here, to keep the
// test's relaxation to minutes) bounds the net force on the wheel, so the contact
// force is within 0.4 % at convergence.
TEST_F(Settled, WheelLoadIsTheWeightCarried) {
  const rw::CaseConfig& c = *config_;
  const double w = (c.vehicle.load_mass_kg + model_->unsprung_mass_kg()) * c.vehicle.gravity_m_per_s2;
  EXPECT_NEAR(result_->wheel_load_N, w, 0.005 * w);
}

// Rail deflection under the wheel (mean vertical displacement of the rail nodes of
// the cross-section nearest the wheel, at 60-100 mm above the foot: around the
// neutral axis, 81 mm, clear of the contact indentation and the pad) against an
// Euler-Bernoulli beam on discrete springs: CN60 with the published I = 3217 cm^4
// (not the mesh's), E = 206 GPa, one 50 MN/m spring per fastener spread as 9
// point springs over the 0.18 m pad, the case's 6 m rail with free ends, loaded
// with the weight W at the wheel x. Tolerance 10 %: the meshed profile's I is 1.3 %
// above the published one, shear deformation (Timoshenko) adds about 2-4 % over a
// 0.65 m span, the slab under the pads adds < 1 % of support compliance and the
// coarse mesh (one-point hexes with hourglass control) is a few percent soft or
// stiff in bending.
TEST_F(Settled, RailDeflectionMatchesBeamOnDiscreteSupports) {
  const rw::TrackModel& m = *model_;
  const rw::CaseConfig& c = *config_;
  const rw::Domain& d = *m.domain;
  const double xw = d.nodes.x[m.hub_node];
  // Nodes of the rail (elements of the rail steel block) nearest the wheel's x.
  std::vector<char> rail(m.mesh.node_count(), 0);
  for (std::size_t e = 0; e < m.mesh.element_count(); ++e)
    if (m.mesh.part[e] == rw::mesh::kPartRail)
      for (int k = 0; k < 8; ++k) rail[static_cast<std::size_t>(m.mesh.hex[8 * e + k])] = 1;
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < rail.size(); ++i)
    if (rail[i]) best = std::min(best, std::abs(m.mesh.x[i] - xw));
  double sum = 0;
  int n = 0;
  for (std::size_t i = 0; i < rail.size(); ++i)
    if (rail[i] && std::abs(std::abs(m.mesh.x[i] - xw) - best) < 1e-9 && m.mesh.z[i] > 0.06 && m.mesh.z[i] < 0.10) {
      sum += d.nodes.z[i] - m.mesh.z[i];
      ++n;
    }
  ASSERT_GT(n, 3);
  const double measured = -sum / n;

  const double ei = 206e9 * 3217e-8;
  const double w = (c.vehicle.load_mass_kg + m.unsprung_mass_kg()) * c.vehicle.gravity_m_per_s2;
  std::vector<rw::test::SpringAt> springs;
  for (const rw::mesh::Fastener& f : m.mesh.fasteners)
    for (int j = 0; j < 9; ++j)
      springs.push_back({f.x + c.fasteners.pad_length_m * (j / 8.0 - 0.5), c.fasteners.stiffness_N_per_m / 9});
  const double half = 0.5 * c.rail.length_m;
  const double expected = rw::test::discrete_beam_deflection(ei, -half, half, springs, xw, w);
  const double winkler = rw::test::winkler_deflection(ei, c.fasteners.stiffness_N_per_m / c.fasteners.spacing_m, w);
  RecordProperty("measured_mm", std::to_string(measured * 1e3));
  RecordProperty("discrete_beam_mm", std::to_string(expected * 1e3));
  std::printf("rail deflection under the wheel: model %.4f mm, discrete beam %.4f mm, Winkler %.4f mm\n",
              measured * 1e3, expected * 1e3, winkler * 1e3);
  EXPECT_NEAR(measured, expected, 0.10 * expected);
}

}  // namespace
