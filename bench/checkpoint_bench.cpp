// Checkpoint cost on the coarse demo model: the coarse track mesh (mesh/, default case:
// about 73k nodes, 58k hexahedra) as a Domain (elastic steel and concrete blocks,
// fastener pad springs, the hub bore as a rigid body, slab bottom fixed) with wheel /
// rail contact, after 5 steps.
//   BM_CheckpointCapture      captureSolver: the snapshot bytes in memory.
//   BM_CheckpointWrite        capture + CheckpointStore::write (header, CRC-32, temp
//                             file, fsync, rename, pruning) into build/bench_checkpoint/.
//   BM_CheckpointRestore      readNewest (read, checks) + restoreSolver (backup, read).
// Counters: file_bytes (one checkpoint), estimate_bytes (cases/resources' estimate),
// estimate_memory_bytes (its solver + contact + checkpoint buffers + base: compare
// with the peak RSS of the run, /usr/bin/time -v).
// Run: build/bin/railweld-bench --benchmark_filter=Checkpoint --benchmark_repetitions=3
#include "cases/checkpoint/checkpoint_file.hpp"
#include "cases/checkpoint/solver_snapshot.hpp"
#include "cases/resources/resource_estimate.hpp"
#include "kernels/contact/contact_interface.hpp"
#include "kernels/hex_geometry.hpp"
#include "mesh/build_track_model.hpp"

#include <benchmark/benchmark.h>

#include <filesystem>
#include <memory>

namespace rw {
namespace {

Material elasticMaterial(const char* name, double rho, double e, double nu) {
  Material m;
  m.name = name, m.density = rho, m.youngs_modulus = e, m.poisson = nu;
  return m;
}

ContactSurface surfaceOf(const char* name, const mesh::TrackModelMesh& m, const mesh::Surface& s,
                         const std::vector<double>& bulk_of_element) {
  ContactSurface c;
  c.name = name;
  for (std::size_t q = 0; q < s.quads.size(); ++q) {
    c.quads.push_back({s.quads[q][0], s.quads[q][1], s.quads[q][2], s.quads[q][3]});
    const std::int32_t e = s.quad_element[q];
    double x[8], y[8], z[8];
    for (int i = 0; i < 8; ++i) {
      const std::int32_t n = m.hex[8 * e + i];
      x[i] = m.x[n], y[i] = m.y[n], z[i] = m.z[n];
    }
    c.bulk_modulus.push_back(bulk_of_element[e]);
    c.element_volume.push_back(hex::volume(x, y, z));
  }
  return c;
}

struct CoarseModel {
  Domain d;
  std::unique_ptr<ContactInterface> contact;
  ModelCounts counts;

  CoarseModel() {
    mesh::TrackModelParams p;
    p.mesh = mesh::mesh_preset("coarse");
    const mesh::TrackModelMesh m = mesh::build_track_model_mesh(p);
    const std::int32_t ref = static_cast<std::int32_t>(m.node_count());  // the hub's reference node
    d.nodes.resize(m.node_count() + 1);
    d.nodes.x0[ref] = d.nodes.x[ref] = m.wheel.centre[0];
    d.nodes.y0[ref] = d.nodes.y[ref] = m.wheel.centre[1];
    d.nodes.z0[ref] = d.nodes.z[ref] = m.wheel.centre[2];
    for (std::size_t n = 0; n < m.node_count(); ++n) {
      d.nodes.x0[n] = d.nodes.x[n] = m.x[n];
      d.nodes.y0[n] = d.nodes.y[n] = m.y[n];
      d.nodes.z0[n] = d.nodes.z[n] = m.z[n];
    }
    const Material steel = elasticMaterial("steel", 7850, 206e9, 0.3), concrete = elasticMaterial("concrete", 2400, 35e9, 0.2);
    std::vector<double> bulk(m.element_count());
    for (const mesh::ElementBlock& b : m.blocks) {
      const Material& mat = b.material == mesh::kSlabConcrete ? concrete : steel;
      std::vector<std::array<std::int32_t, 8>> conn;
      for (std::int32_t e = b.begin; e < b.end; ++e) {
        std::array<std::int32_t, 8> c;
        for (int i = 0; i < 8; ++i) c[i] = m.hex[8 * e + i];
        conn.push_back(c);
        bulk[e] = elasticConstants(mat).bulk;
      }
      d.blocks.push_back(makeHexBlock(m.material_names[b.material], mat, {}, {}, conn, d.nodes.count));
    }
    for (const mesh::Fastener& f : m.fasteners)
      for (const mesh::PadSpring& s : f.springs)
        d.springs.add(s.rail_node, s.slab_node, 0.0, 20e6 * s.weight, 50e6 * s.weight, 0.0, 0.0, 1e4 * s.weight);
    VelocityConstraint fix;
    fix.name = "slab bottom";
    fix.nodes = m.node_sets.at("slab_bottom");
    d.constraints.push_back(fix);
    RigidBody hub;
    hub.spec.name = "hub";
    hub.spec.reference_node = ref;
    hub.spec.members = m.node_sets.at("hub_bore");
    hub.spec.place_reference_at_centre_of_mass = true;
    d.rigid_bodies.push_back(hub);  // no point mass on the reference: main's initRigidBody would misplace it
    d.gravity = {0, 0, -9.81};
    const ContactSurface wheel = surfaceOf("wheel_tread", m, m.surfaces.at("wheel_tread"), bulk);
    const ContactSurface rail = surfaceOf("rail_top", m, m.surfaces.at("rail_top"), bulk);
    contact = std::make_unique<ContactInterface>(d, wheel, rail, ContactParams{});
    d.addContributor(contact.get());
    d.finalize();
    contact->scanPenetration(d.nodes);
    for (int s = 0; s < 5; ++s) d.step();
    counts.nodes = d.nodes.count, counts.elements = m.element_count(), counts.blocks = d.blocks.size();
    for (int s = 0; s < 2; ++s)
      counts.contact_nodes += contact->surface(s).nodes.size(), counts.contact_faces += contact->surface(s).faceCount();
    counts.springs = d.springs.size();
    counts.rigid_members = hub.spec.members.size();
  }
  std::vector<std::byte> capture() const {
    const ContactInterface* c = contact.get();
    return captureSolver(d, std::span<const ContactInterface* const>(&c, 1));
  }
};

CoarseModel& model() {
  static CoarseModel m;
  return m;
}

const std::filesystem::path kDir = "bench_checkpoint";

void counters(benchmark::State& state, double bytes) {
  state.counters["file_bytes"] = bytes + kCheckpointHeaderSize;
  const ResourceEstimate e = estimateResources(model().counts, OutputPlan{});
  state.counters["estimate_bytes"] = e.checkpoint_file;
  // The estimate of what this process holds: solver, contact, checkpoint buffers, base.
  state.counters["estimate_memory_bytes"] = e.solver + e.contact + e.checkpoint_buffers + e.base;
  state.counters["nodes"] = static_cast<double>(model().counts.nodes);
  state.counters["elements"] = static_cast<double>(model().counts.elements);
}

void BM_CheckpointCapture(benchmark::State& state) {
  std::size_t n = 0;
  for (auto _ : state) n = model().capture().size();
  counters(state, double(n));
}
BENCHMARK(BM_CheckpointCapture)->Unit(benchmark::kMillisecond);

void BM_CheckpointWrite(benchmark::State& state) {
  CheckpointStore store(kDir, 1);
  std::size_t n = 0;
  std::int64_t step = 0;
  for (auto _ : state) {
    const std::vector<std::byte> b = model().capture();
    store.write(++step, 0.0, b, {});
    n = b.size();
  }
  counters(state, double(n));
}
BENCHMARK(BM_CheckpointWrite)->Unit(benchmark::kMillisecond);

void BM_CheckpointRestore(benchmark::State& state) {
  CheckpointStore store(kDir, 1);
  store.write(1, 0.0, model().capture(), {});
  CoarseModel& m = model();
  ContactInterface* c = m.contact.get();
  std::vector<std::string> refusals;
  for (auto _ : state) {
    const auto ck = store.readNewest(
        refusals, [&](const Checkpoint& k) { restoreSolver(m.d, std::span<ContactInterface* const>(&c, 1), k.solver); });
    benchmark::DoNotOptimize(ck);
  }
  counters(state, double(m.capture().size()));
}
BENCHMARK(BM_CheckpointRestore)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace rw
