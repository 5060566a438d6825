#include "cases/output/field_output.hpp"

#include "cases/output/atomic_file.hpp"
#include "cases/output/vtu_writer.hpp"
#include "cases/pictures/run_layout.hpp"
#include "cases/run/probes/element_stress.hpp"

#include <cstdio>
#include <vector>

namespace rw::output {

void write_field_output(RunState& s, const std::filesystem::path& dir, double t_s) {
  const TrackModel& m = s.model;
  const NodeState& n = m.domain->nodes;
  const std::size_t nn = m.mesh.node_count(), ne = m.mesh.element_count();
  std::vector<double> disp(3 * nn), vel(3 * nn), eps(ne);
  for (std::size_t i = 0; i < nn; ++i) {
    disp[3 * i] = n.x[i] - m.mesh.x[i], disp[3 * i + 1] = n.y[i] - m.mesh.y[i], disp[3 * i + 2] = n.z[i] - m.mesh.z[i];
    vel[3 * i] = n.vx[i], vel[3 * i + 1] = n.vy[i], vel[3 * i + 2] = n.vz[i];
  }
  m.contact->nodalPressure(s.node_pressure);
  element_von_mises(m, s.element_vm);
  for (std::size_t b = 0; b < m.domain->blocks.size(); ++b)
    for (std::size_t e = 0; e < m.domain->blocks[b].count; ++e)
      eps[static_cast<std::size_t>(mesh_element(m, b, e))] = m.domain->blocks[b].eps_p[e];

  const VtuHexMesh mesh{m.mesh.x, m.mesh.y, m.mesh.z, m.mesh.hex};
  const VtuArray points[] = {
      {pictures::kDisplacementArray, 3, disp, {}},
      {pictures::kVelocityArray, 3, vel, {}},
      {pictures::kContactPressureArray, 1, std::span<const double>(s.node_pressure).first(nn), {}},
  };
  const VtuArray cells[] = {
      {pictures::kVonMisesArray, 1, s.element_vm, {}},
      {pictures::kPlasticStrainArray, 1, eps, {}},
      {pictures::kPartArray, 1, {}, m.mesh.part},
      {pictures::kMaterialArray, 1, {}, m.mesh.material},
  };
  char name[32];
  std::snprintf(name, sizeof name, "fields/f%04zu.vtu", s.fields.size());
  std::filesystem::create_directories(dir / "fields");
  write_atomic_with(dir / name, [&](const std::filesystem::path& tmp) { write_vtu(tmp.string(), mesh, points, cells); });
  s.fields.push_back({t_s, name});
}

void write_fields_index(const RunState& s, const std::filesystem::path& dir) {
  std::string x = "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"1.0\" byte_order=\"LittleEndian\">\n"
                  "  <Collection>\n";
  char buf[64];
  for (const FieldRecord& f : s.fields) {
    std::snprintf(buf, sizeof buf, "%.17g", f.t_s);
    x += "    <DataSet timestep=\"" + std::string(buf) + "\" part=\"0\" file=\"" + f.file + "\"/>\n";
  }
  x += "  </Collection>\n</VTKFile>\n";
  write_file_atomic(dir / pictures::kFieldsIndex, x);
}

}  // namespace rw::output
