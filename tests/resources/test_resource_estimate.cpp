// The resource estimate against what the program really allocates and writes: the
// checkpoint size against a real snapshot of the restart model (an upper bound,
// tight but for the bounded candidate lists), one field frame against a file written
// by the VTU writer with the listed arrays, the solver and contact memory against
// glibc's count of allocated heap bytes (mallinfo2) for an 11k-element model; the
// refusal messages. (No CaseConfig here: its Hardening clashes with the kernels'.)
#include "cases/checkpoint/checkpoint_file.hpp"
#include "cases/checkpoint/solver_snapshot.hpp"
#include "cases/output/vtu_writer.hpp"
#include "cases/resources/resource_estimate.hpp"
#include "tests/checkpoint/restart_model.hpp"

#include <gtest/gtest.h>
#include <malloc.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>

namespace rw {
namespace {

ModelCounts countsOf(const test::RestartModel& m) {
  ModelCounts c;
  c.nodes = m.d.nodes.count;
  for (const HexBlock& b : m.d.blocks) c.elements += b.count;
  c.blocks = m.d.blocks.size();
  for (int s = 0; s < 2; ++s) {
    c.contact_nodes += m.contact->surface(s).nodes.size();
    c.contact_faces += m.contact->surface(s).faceCount();
  }
  c.rigid_members = m.d.rigid_bodies[0].spec.members.size();
  c.springs = m.d.springs.size();
  return c;
}

// Upper bound on the real snapshot, by at most the fixed-field allowance (4 KiB), the
// element padding of the blocks and the 16 B per contact node kept for candidates.
TEST(ResourceEstimate, CheckpointSizeBoundsTheRealSnapshot) {
  test::RestartModel m(2);
  while (m.d.cycle() < 20) ASSERT_TRUE(m.d.step().ok());
  const std::vector<const ContactInterface*> cs{m.contact.get()};
  const double real = static_cast<double>(captureSolver(m.d, cs).size()) + kCheckpointHeaderSize;
  const ModelCounts c = countsOf(m);
  const double est = estimateResources(c, OutputPlan{}).checkpoint_file;
  EXPECT_GE(est, real);
  EXPECT_LE(est, real + 4096.0 + 176.0 * 64 * c.blocks + 16.0 * c.contact_nodes) << est << " vs " << real;
}

// A frame with the arrays the estimate lists, written by the VTU writer: within 2 %.
TEST(ResourceEstimate, FieldFrameMatchesTheVtuWriter) {
  test::RestartModel m(2);
  const ModelCounts c = countsOf(m);
  std::vector<std::int32_t> hex;
  for (const HexBlock& b : m.d.blocks)
    for (std::size_t e = 0; e < b.count; ++e)
      for (int i = 0; i < 8; ++i) hex.push_back(b.conn[i][e]);
  const std::size_t nn = c.nodes, ne = c.elements;
  const std::vector<double> v3(3 * nn, 0.123456789), v1(nn, 1.5e6), cell(ne, 2.5e8);
  const std::vector<std::int32_t> ids(ne, 1);
  const output::VtuArray points[] = {{"displacement", 3, v3, {}}, {"velocity", 3, v3, {}}, {"pressure", 1, v1, {}}};
  const output::VtuArray cells[] = {{"von_mises", 1, cell, {}}, {"plastic_strain", 1, cell, {}},
                                    {"part", 1, {}, ids}, {"material", 1, {}, ids}};
  const auto file = std::filesystem::temp_directory_path() / ("rw_frame_" + std::to_string(::getpid()) + ".vtu");
  output::write_vtu(file.string(),
                    {std::span<const double>(m.d.nodes.x.data(), nn), std::span<const double>(m.d.nodes.y.data(), nn),
                     std::span<const double>(m.d.nodes.z.data(), nn), hex},
                    points, cells);
  const double real = static_cast<double>(std::filesystem::file_size(file));
  std::filesystem::remove(file);
  OutputPlan plan;
  plan.fields = true;  // static: one frame
  const ResourceEstimate e = estimateResources(c, plan);
  ASSERT_EQ(e.field_frames, 1u);
  EXPECT_NEAR(e.fields / real, 1.0, 0.02) << e.fields << " vs " << real;
}

#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
#define RW_REAL_MALLOC 0
#else
#define RW_REAL_MALLOC 1
#endif

double heapInUse() {
  const struct mallinfo2 mi = mallinfo2();
  return static_cast<double>(mi.uordblks + mi.hblkhd);
}

// The solver and contact estimate against the heap the model really holds: not below
// it, not above twice it.
TEST(ResourceEstimate, SolverMemoryAgainstTheAllocator) {
  if (!RW_REAL_MALLOC) GTEST_SKIP() << "the sanitizer's allocator does not report glibc's mallinfo2";
  const double before = heapInUse();
  test::RestartModel m(4);
  ASSERT_TRUE(m.d.step().ok());
  const double used = heapInUse() - before;
  const ResourceEstimate e = estimateResources(countsOf(m), OutputPlan{});
  const double est = e.solver + e.contact;
  std::printf("solver + contact: estimate %.0f B, heap %.0f B (ratio %.2f)\n", est, used, est / used);
  EXPECT_GE(est, used) << "estimate " << est << " B, heap " << used << " B";
  EXPECT_LE(est, 2.0 * used) << "estimate " << est << " B, heap " << used << " B";
}

TEST(ResourceEstimate, RefusalsNameTheLimitAndTheRemedy) {
  ModelCounts c;
  c.nodes = 5'000'000, c.elements = 4'500'000, c.contact_nodes = 100'000, c.contact_faces = 100'000;
  OutputPlan plan;
  plan.rolling = true, plan.distance_m = 1.7, plan.history_interval_m = 1e-3, plan.field_interval_m = 0.05;
  plan.fields = true;
  const ResourceEstimate e = estimateResources(c, plan);
  ResourceLimits l = resolveLimits(1.0, 0.0, std::filesystem::temp_directory_path() / "not/yet/made");
  EXPECT_EQ(l.memory, 1024.0 * 1024.0 * 1024.0);
  EXPECT_GT(l.disk_free, 0.0);  // measured at the nearest existing parent
  std::string why = checkResources(e, l);
  EXPECT_NE(why.find("GiB of memory, above limits.memory_limit_GiB = 1.0"), std::string::npos) << why;
  EXPECT_NE(why.find("mesh.preset"), std::string::npos) << why;
  EXPECT_EQ(why.find('\n'), std::string::npos);
  l.memory = 1e15, l.disk = 1024.0 * 1024.0 * 1024.0;
  why = checkResources(e, l);
  EXPECT_NE(why.find("above limits.disk_limit_GiB"), std::string::npos) << why;
  l.disk = 0.0, l.disk_free = 1e6;
  why = checkResources(e, l);
  EXPECT_NE(why.find("free where the output goes"), std::string::npos) << why;
  l.disk_free = 1e15;
  EXPECT_EQ(checkResources(e, l), "");
}

}  // namespace
}  // namespace rw
