// TrackModelMesh: the whole model mesh handed to the rest of the program. Owning,
// plain arrays, SI units (m). Frame: x along the track (direction of travel), weld
// centre at x = 0; z up; y lateral, + toward the track centre, y = 0 on the rail
// axis at the foot.
//
// Elements are 8-node hexahedra in VTK order (nodes 0-3 one face, counter-clockwise
// seen from nodes 4-7), positive Jacobian at every corner. Elements are sorted by
// material so that each material is one contiguous range (`blocks`), and inside a
// material part by part in each part's sweep-local order (section quad by quad, each
// along the sweep); nodes part by part, section node by section node along the sweep
// (the slab with x fastest).
#pragma once

#include <array>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace rw::mesh {

using Index = std::int32_t;

// Part ids (cell array "part") and material ids (cell array "material").
enum Part : Index { kPartRail = 0, kPartWheel = 1, kPartSlab = 2, kPartWeld = 3 };
enum Material : Index { kRailSteel = 0, kWeldMetal = 1, kWheelSteel = 2, kSlabConcrete = 3 };

// Quads of a surface: node ids ordered counter-clockwise seen from outside (the
// right-hand normal points out of the owning element), each with its element, and
// two triangles per quad with the same orientation: (q0, q1, q2) and (q0, q2, q3).
struct Surface {
  std::vector<std::array<Index, 4>> quads;
  std::vector<Index> quad_element;
  std::vector<std::array<Index, 3>> triangles;
};

// A fastener's rail pad: linear springs between a rail-foot bottom node and the
// nearest slab-top node, weights summing to 1 (area-tributary over the pad area).
// Convention: the fastener stiffness k (vertical, along global z) and k_lat (along
// global y) act on each pair with k * weight; the force on the rail node is
// k * weight * (u_slab - u_rail) . e for e = e_z (resp. e_y).
struct PadSpring {
  Index rail_node, slab_node;
  double weight;
};
struct Fastener {
  double x;  // pad centre [m]
  std::vector<PadSpring> springs;
};

struct ElementBlock {
  Index material;
  Index begin, end;  // element range [begin, end)
};

struct WheelPlacement {
  std::array<double, 3> centre;        // axle point in the rolling-circle plane [m]
  std::array<double, 3> axle{0, 1, 0}; // axle direction
  double rolling_radius;               // [m]
  double rolling_plane_y;              // y of the rolling circle [m]
  std::array<double, 3> contact_point; // initial contact point (zero gap) [m]
  double contact_rail_v;               // lateral position of the contact on the upright rail [m]
  // Wheel material angle (0 at the initial contact point, + toward +x, the arc that
  // comes down onto the rail as the wheel rolls forward): fine arc and rolled arc.
  double fine_arc_begin, fine_arc_end, path_arc_begin, path_arc_end;  // [rad]
  bool slope_matched;         // false: no crown point had the tread slope, the crown top was used
  int circumferential_cells;  // wheel cells around the rim
  int transition_rows;        // circumferential 3-to-1 sweep transitions in the wheel (0..3)
};

struct MeshQuality {
  double min_scaled_jacobian = 1;  // over all corners of all elements
  Index min_scaled_jacobian_element = -1;
  double max_aspect_ratio = 1;     // longest / shortest edge of an element
  Index max_aspect_ratio_element = -1;
  double min_edge_m = 0;           // shortest element edge
  double min_characteristic_length_m = 0;  // min over elements of volume / largest face area
  Index min_characteristic_length_element = -1;
  double max_neighbour_ratio_x = 1;  // largest size ratio of neighbouring rail layers
  double rail_fine_size_m = 0;       // largest rail-top edge in the fine zone and band
  double wheel_fine_size_m = 0;      // largest tread edge in the fine arc and band
};

struct TrackModelMesh {
  std::vector<double> x, y, z;   // node coordinates
  std::vector<Index> hex;        // 8 node ids per element
  std::vector<Index> part;       // per element, Part
  std::vector<Index> material;   // per element, Material
  std::vector<std::string> part_names{"rail", "wheel", "slab", "weld"};
  std::vector<std::string> material_names{"rail_steel", "weld_metal", "wheel_steel", "slab_concrete"};
  std::vector<ElementBlock> blocks;  // one per material, in element order
  std::map<std::string, std::vector<Index>> node_sets, element_sets;
  std::map<std::string, Surface> surfaces;
  std::vector<Fastener> fasteners;
  WheelPlacement wheel;
  MeshQuality quality;
  double rail_cant_rad = 0;  // rail rotation about x toward the track centre

  std::size_t node_count() const { return x.size(); }
  std::size_t element_count() const { return part.size(); }
};

}  // namespace rw::mesh
