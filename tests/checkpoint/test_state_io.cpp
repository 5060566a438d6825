// Bitwise restart at the Domain + contact level. The reference is the uninterrupted
// run of the same model: after snapshotting at step k, loading the bytes into a
// freshly built model and stepping on to N, every state array (and the snapshot of
// the whole state) equals the uninterrupted run's bit for bit, for k just before a
// contact search, just after one, in between, and with another thread count after
// the restart. Plus: the model exercises what it claims (plasticity, friction,
// several searches, the rigid body), and snapshots of another model are refused.
#include "kernels/contact/contact_state_io.hpp"
#include "kernels/state_io.hpp"
#include "tests/checkpoint/restart_model.hpp"

#include <gtest/gtest.h>
#include <omp.h>

#include <cstring>
#include <vector>

namespace rw {
namespace {

constexpr int kSteps = 160;

std::vector<std::byte> snapshot(const test::RestartModel& m) {
  ByteWriter w;
  writeDomainState(m.d, w);
  writeContactState(*m.contact, w);
  return w.take();
}

void restore(test::RestartModel& m, const std::vector<std::byte>& bytes) {
  ByteReader r(bytes);
  readDomainState(m.d, r);
  readContactState(*m.contact, r);
  ASSERT_EQ(r.remaining(), 0u);
}

void stepTo(test::RestartModel& m, int n) {
  while (m.d.cycle() < n) ASSERT_TRUE(m.d.step().ok()) << "step " << m.d.cycle();
}

template <class V>
void expectSameBits(const V& a, const V& b, const char* what) {
  ASSERT_EQ(a.size(), b.size()) << what;
  EXPECT_EQ(std::memcmp(a.data(), b.data(), a.size() * sizeof(a[0])), 0) << what;
}

// The arrays compared directly (not through the serializer), then the whole snapshot.
void expectSameState(const test::RestartModel& a, const test::RestartModel& b) {
  const NodeState &na = a.d.nodes, &nb = b.d.nodes;
  expectSameBits(na.x, nb.x, "x"), expectSameBits(na.y, nb.y, "y"), expectSameBits(na.z, nb.z, "z");
  expectSameBits(na.vx, nb.vx, "vx"), expectSameBits(na.vy, nb.vy, "vy"), expectSameBits(na.vz, nb.vz, "vz");
  expectSameBits(na.fx, nb.fx, "fx"), expectSameBits(na.fy, nb.fy, "fy"), expectSameBits(na.fz, nb.fz, "fz");
  for (std::size_t k = 0; k < a.d.blocks.size(); ++k) {
    const HexBlock &ba = a.d.blocks[k], &bb = b.d.blocks[k];
    expectSameBits(ba.sxx, bb.sxx, "sxx"), expectSameBits(ba.szx, bb.szx, "szx");
    expectSameBits(ba.eps_p, bb.eps_p, "eps_p"), expectSameBits(ba.hg[7], bb.hg[7], "hourglass");
  }
  const RigidBody &ra = a.d.rigid_bodies[0], &rb = b.d.rigid_bodies[0];
  EXPECT_EQ(std::memcmp(&ra.orientation, &rb.orientation, sizeof ra.orientation), 0);
  EXPECT_EQ(std::memcmp(&ra.angular_momentum, &rb.angular_momentum, sizeof ra.omega), 0);
  const EnergyLedger ea = a.d.energy(), eb = b.d.energy();
  EXPECT_EQ(std::memcmp(&ea, &eb, sizeof ea), 0) << ea.describe() << "\n" << eb.describe();
  std::vector<double> pa(na.count), pb(nb.count);
  a.contact->nodalPressure(pa), b.contact->nodalPressure(pb);
  expectSameBits(pa, pb, "contact pressure");
  EXPECT_EQ(a.contact->output().searches, b.contact->output().searches);
  EXPECT_EQ(a.d.time(), b.d.time());
  EXPECT_EQ(snapshot(a), snapshot(b)) << "some serialized state differs";
}

struct Reference {
  test::RestartModel m;
  std::vector<std::int64_t> searches;  // after each step
  Reference() {
    searches.push_back(m.contact->output().searches);
    for (int s = 0; s < kSteps; ++s) {
      EXPECT_TRUE(m.d.step().ok());
      searches.push_back(m.contact->output().searches);
    }
  }
};

const Reference& reference() {
  static const Reference r;
  return r;
}

// The model does what the test needs it to: several searches, plastic strain,
// friction work, a moving rigid body.
TEST(Restart, ModelExercisesPlasticityFrictionSearchesRigidBody) {
  const Reference& r = reference();
  EXPECT_GE(r.searches.back() - r.searches.front(), 5);
  double eps = 0.0;
  for (double e : r.m.d.blocks[0].eps_p) eps = std::max(eps, e);
  EXPECT_GT(eps, 0.0);
  EXPECT_GT(r.m.contact->output().friction_dissipation, 0.0);
  EXPECT_GT(r.m.contact->output().active, 0);
  EXPECT_GT(r.m.d.nodes.x[r.m.ref], 0.1 + 0.5 * r.m.d.time() * 0.99);
}

// Restarts from step k, for k right before a search, right after one and in between.
TEST(Restart, BitwiseEqualToUninterruptedRun) {
  const Reference& r = reference();
  std::vector<int> ks;
  for (int k = 2; k + 1 < kSteps && ks.size() < 2; ++k)
    if (r.searches[k + 1] > r.searches[k]) ks.push_back(k);  // step k (the next one) searches
  ASSERT_EQ(ks.size(), 2u);
  ks.push_back(ks[0] + 1);          // the step after a search
  ks.push_back((ks[0] + ks[1]) / 2);  // between searches
  ks.push_back(kSteps - 1);
  for (int k : ks) {
    SCOPED_TRACE("restart at step " + std::to_string(k));
    test::RestartModel first;
    stepTo(first, k);
    const std::vector<std::byte> bytes = snapshot(first);
    test::RestartModel resumed;
    restore(resumed, bytes);
    EXPECT_EQ(resumed.d.cycle(), k);
    stepTo(resumed, kSteps);
    expectSameState(resumed, r.m);
  }
}

// A snapshot written with one thread resumes with two to the same bits (the kernels are
// thread-count independent; the snapshot holds no per-thread state).
TEST(Restart, ThreadCountMayChangeAtRestart) {
  const Reference& r = reference();
  const int saved = omp_get_max_threads();
  omp_set_num_threads(1);
  test::RestartModel first;
  stepTo(first, 40);
  const std::vector<std::byte> bytes = snapshot(first);
  omp_set_num_threads(2);
  test::RestartModel resumed;
  restore(resumed, bytes);
  stepTo(resumed, kSteps);
  omp_set_num_threads(saved);
  expectSameState(resumed, r.m);
}

TEST(Restart, SnapshotOfAnotherModelIsRefused) {
  test::RestartModel m;
  stepTo(m, 3);
  ByteWriter w;
  writeDomainState(m.d, w);
  // Another mesh: one more node.
  Domain other;
  other.nodes.resize(m.d.nodes.count + 1);
  ByteReader r(w.data());
  EXPECT_THROW(readDomainState(other, r), std::logic_error);  // not finalized
  test::RestartModel moved;
  moved.d.nodes.x0[0] += 1e-9;  // same counts, another reference geometry
  ByteReader r2(w.data());
  try {
    readDomainState(moved.d, r2);
    ADD_FAILURE() << "accepted a snapshot of another model";
  } catch (const StateFormatError& e) {
    EXPECT_NE(std::string(e.what()).find("fingerprint"), std::string::npos) << e.what();
  }
}

TEST(Restart, TruncatedSnapshotIsRefused) {
  test::RestartModel m;
  stepTo(m, 3);
  std::vector<std::byte> bytes = snapshot(m);
  for (std::size_t cut : {std::size_t{0}, std::size_t{3}, bytes.size() / 2, bytes.size() - 1}) {
    std::vector<std::byte> part(bytes.begin(), bytes.begin() + static_cast<std::ptrdiff_t>(cut));
    test::RestartModel fresh;
    EXPECT_THROW(restore(fresh, part), StateFormatError) << "cut at " << cut;
  }
}

}  // namespace
}  // namespace rw
