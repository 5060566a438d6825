// A section mesh swept along s with 3-to-1 transitions between sweep levels
// (sweep_levels.hpp, section_levels.hpp). Each section node carries the node
// positions of its level; a quad with one level becomes a column of hexahedra; a
// transition quad (finer nodes on one edge or one corner) becomes, per merged cell,
// the edge template (4 hexahedra: the 2D 3-to-1 pattern in the (sweep, depth) plane
// extruded across the quad) or the corner template (5 hexahedra); both put their
// inner nodes on the quad's rungs (edges joining a coarse to a fine node) about one
// fine sweep cell from the coarse node (rung_fraction, transition_templates.hpp), and
// the corner template one more pair inside the quad.
//
// Numbering (for memory locality in the solver): the nodes of section node 0 at
// every position of its level, then those of node 1, ...; then the rung and corner
// nodes, rung by rung. Hexahedra quad by quad, each along the sweep, so that the
// corners of consecutive hexahedra are mostly runs of consecutive nodes.
// Internal to rw_mesh.
#pragma once

#include "mesh/part_mesh.hpp"
#include "mesh/section_mesh.hpp"
#include "mesh/sweep_levels.hpp"

#include <functional>
#include <utility>
#include <vector>

namespace rw::mesh {

struct SweepInput {
  const SectionMesh* section;
  const SweepLevels* levels;
  const std::vector<int>* node_level;  // per section node (section_node_levels)
  // true when (section first coordinate, second coordinate, s) is left-handed: each
  // hexahedron then takes its larger-s face first, so that its Jacobian is positive.
  bool reversed = false;
  double min_gap = 0;  // rung inner nodes' least distance from the fine node (rung_fraction) [m]
  // Global position of the section point p at sweep position s.
  std::function<std::array<double, 3>(const Vec2& p, double s)> place;
  // Part and material of a hexahedron from its section quad and the sweep range of
  // its (coarse) cell.
  std::function<std::pair<Index, Index>(int quad, double s_lo, double s_hi)> classify;
};

struct SweptPart {
  PartMesh mesh;
  std::vector<double> node_s;  // sweep position of each node
  struct TaggedFace {
    EdgeTag tag;
    NamedFace face;
  };
  std::vector<TaggedFace> tagged;  // faces lying on tagged section edges
  std::vector<NamedFace> ends[2];  // open sweeps: faces at the first / last position
};

SweptPart sweep_section(const SweepInput& in);

}  // namespace rw::mesh
