// The wheel body: the wheel section revolved about the axle with circumferential
// sweep levels (sweep_levels.hpp, arc length at the rolling radius): level 0 (contact
// size over the arc that rolls across the fine zone, path size over the rest of the
// rolled arc, graded beyond) in the tread band down to mesh.path_depth_m and in small
// section cells; 3-to-1 coarser levels deeper in the rim, in the web and the hub,
// where the circumference shrinks with the radius. Internal to rw_mesh.
#pragma once

#include "mesh/params.hpp"
#include "mesh/part_mesh.hpp"
#include "mesh/section_mesh.hpp"
#include "mesh/sweep_levels.hpp"
#include "mesh/wheel_profile.hpp"

namespace rw::mesh {

struct WheelPart {
  PartMesh mesh;
  SectionMesh section;
  SweepLevels levels;           // level 0: arc lengths at the rolling radius, from the initial contact
  std::vector<int> node_level;  // sweep level of each section node
  double fine_arc_begin, fine_arc_end, path_arc_begin, path_arc_end;  // material angle [rad]
  int circumferential_cells;  // level 0 (tread band)
  int transition_levels;      // circumferential 3-to-1 transitions (sweep levels - 1)
};

// centre: axle point in the rolling-circle plane (x, y, z) [m]; contact_a: lateral
// position of the contact line on the tread (the fine band covers it and a = 0).
WheelPart build_wheel_part(const TrackModelParams& p, const TreadProfile& tread, const std::array<double, 3>& centre,
                           double contact_a);

}  // namespace rw::mesh
