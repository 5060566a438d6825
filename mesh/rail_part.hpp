// The rail body: the section mesh swept along x with sweep levels (sweep_levels.hpp):
// level 0 (contact size in the fine zone, path size over the rest of the rolling path,
// graded to the coarse size) in the crown band down to mesh.path_depth_m and in small
// section cells; coarser levels (3-to-1 in x, then again) deeper in the head, in the
// web and the foot. Laid on the cant, the weld shape added to the head, the weld band
// its own part and material. Internal to rw_mesh.
#pragma once

#include "mesh/params.hpp"
#include "mesh/part_mesh.hpp"
#include "mesh/rail_profile.hpp"
#include "mesh/section_mesh.hpp"
#include "mesh/sweep_levels.hpp"
#include "mesh/weld_shape.hpp"

#include <vector>

namespace rw::mesh {

struct RailPart {
  PartMesh mesh;
  SectionMesh section;
  SweepLevels levels;           // level 0: the x positions of the finest node layers
  std::vector<int> node_level;  // sweep level of each section node
};

// The fine band covers the contact line and the line under the rolling circle
// (contact_v, rolling_v: rail-local lateral positions) plus the band half-width.
RailPart build_rail_part(const TrackModelParams& p, const RailSection& section, double cant, double contact_v,
                         double rolling_v, const WeldShape& weld);

}  // namespace rw::mesh
