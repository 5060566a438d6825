#include "cases/config/case_config.hpp"

#include "mesh/params.hpp"

namespace rw {

const char* mesh_preset_name(MeshPreset p) {
  switch (p) {
    case MeshPreset::kMedium: return "medium";
    case MeshPreset::kPaper: return "paper";
    case MeshPreset::kCoarse: break;
  }
  return "coarse";
}

MeshPresetSizes mesh_preset_sizes(MeshPreset p) {
  const mesh::MeshControls m = mesh::mesh_preset(mesh_preset_name(p));
  return {m.contact_size_m, m.coarse_size_m};
}

}  // namespace rw
