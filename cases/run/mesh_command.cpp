#include "cases/run/mesh_command.hpp"

#include "cases/assembly/track_model_params.hpp"
#include "cases/config/case_writer.hpp"
#include "cases/output/atomic_file.hpp"
#include "cases/output/vtu_writer.hpp"
#include "cases/pictures/run_layout.hpp"
#include "cases/run/output_folder.hpp"
#include "mesh/build_track_model.hpp"
#include "mesh/mesh_arrays.hpp"
#include "mesh/mesh_summary.hpp"

#include <cstdio>
#include <exception>
#include <vector>

namespace rw {

int mesh_case(const CaseConfig& c, const std::filesystem::path& out, bool force, bool quiet) {
  if (const std::string why = check_output_folder(out, c, force); !why.empty()) {
    std::fprintf(stderr, "railweld mesh: %s\n", why.c_str());
    return 2;
  }
  try {
    const mesh::TrackModelParams p = track_model_params(c);
    const mesh::TrackModelMesh m = mesh::build_track_model_mesh(p);
    std::filesystem::create_directories(out);
    const auto flags = mesh::node_set_flags(m);
    std::vector<output::VtuArray> point;
    for (const auto& [name, values] : flags) point.push_back({name, 1, {}, values});
    const std::vector<output::VtuArray> cell{{pictures::kPartArray, 1, {}, m.part},
                                             {pictures::kMaterialArray, 1, {}, m.material}};
    output::write_atomic_with(out / "mesh.vtu", [&](const std::filesystem::path& tmp) {
      output::write_vtu(tmp.string(), {m.x, m.y, m.z, m.hex}, point, cell);
    });
    const mesh::PartDensities rho{c.materials.rail.density_kg_per_m3, c.materials.wheel.density_kg_per_m3,
                                  c.slab.density_kg_per_m3, c.materials.rail.density_kg_per_m3};
    output::write_file_atomic(out / "mesh.json", mesh::mesh_summary_json(m, rho, p.mesh));
    output::write_file_atomic(out / pictures::kCaseFile, case_to_toml(c));
    if (!quiet)
      std::fprintf(stderr, "railweld mesh: %zu elements, %zu nodes -> %s\n", m.element_count(), m.node_count(),
                   (out / "mesh.vtu").c_str());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "railweld mesh: %s: %s\n", c.case_info.name.c_str(), e.what());
    return 2;
  }
  return 0;
}

}  // namespace rw
