// Structured quad mesh of the rail cross-section (rail-local (v, w), metres) in
// mapped blocks grouped in seven regions: head centre (vertical columns under the
// crown, then TFI to the jaws), head left / right (skin, side strip and core each),
// web (between the fillet midpoints), foot centre (columns) and foot wings (TFI).
// The crown is fine (SectionSizing::fine) over the fine band and graded outward; the
// head centre carries the running-surface layer (SectionSizing::layer: the same row
// sizes under the whole crown centre), then grows by the grading ratio; web and foot
// use SectionSizing::max. A guarded smoothing pass improves the worst quads outside
// the layer. Quads carry the region id (RailBlock); head quads their depth row
// (SectionMesh::quad_depth_row: the rows of the layer and of the split lines, which
// the head-side blocks continue to the head sides).
#pragma once

#include "mesh/rail_profile.hpp"
#include "mesh/section_mesh.hpp"
#include "mesh/section_sizing.hpp"

namespace rw::mesh {

enum RailBlock : int { kHeadCentre = 0, kHeadLeft, kHeadRight, kWeb, kFootCentre, kFootLeft, kFootRight };

SectionMesh mesh_rail_section(const RailSection& section, const SectionSizing& sizing);

}  // namespace rw::mesh
