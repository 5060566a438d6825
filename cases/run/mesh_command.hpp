// `railweld mesh CASE.toml --out DIR`: the case's mesh as DIR/mesh.vtu (cell arrays
// part and material, point arrays set_<name> of the node sets) and DIR/mesh.json
// (rw::mesh::mesh_summary_json with the case's densities), both atomic, plus
// DIR/case.toml. The same folder rule as a run (another case's folder needs --force).
// Returns 0, or 2 after one error line (mesh error, folder refused).
#pragma once

#include "cases/config/case_config.hpp"

#include <filesystem>

namespace rw {

int mesh_case(const CaseConfig& c, const std::filesystem::path& out_dir, bool force, bool quiet);

}  // namespace rw
