// Mesh surfaces in the forms the solver needs: the contact module's HexFace list
// (block, element in block, face row of hex::kFaces) for a mesh surface, and the
// tributary area of each node of a surface (a quarter of each quad's area per corner),
// for dashpots and foundation springs. The mesh and its blocks are borrowed for the call.
#pragma once

#include "kernels/contact/contact_surface.hpp"
#include "mesh/track_model_mesh.hpp"

#include <cstdint>
#include <utility>
#include <vector>

namespace rw {

// Throws std::invalid_argument when a quad is not a face of its element.
std::vector<HexFace> hex_faces_of_surface(const mesh::TrackModelMesh& m, const mesh::Surface& s);

// (node, area [m^2]) pairs, node ids increasing; areas in the reference configuration.
std::vector<std::pair<std::int32_t, double>> node_tributary_areas(const mesh::TrackModelMesh& m, const mesh::Surface& s);

}  // namespace rw
