// The slab: a structured box under the rail, x over the rail length, y from the
// track centre outward by the slab width (finer under the rail foot), z from the
// slab top (pad height below the rail foot centre) down by the thickness, at least
// two elements thick. Nodes and elements are numbered with x fastest (long runs of
// consecutive nodes along the track). Internal to rw_mesh.
#pragma once

#include "mesh/params.hpp"
#include "mesh/part_mesh.hpp"

#include <vector>

namespace rw::mesh {

struct SlabPart {
  PartMesh mesh;
  std::vector<double> xs, ys, zs;  // grid lines, increasing; zs.back() is the top
  Index node(std::size_t i, std::size_t j, std::size_t k) const {
    return static_cast<Index>((j * zs.size() + k) * xs.size() + i);
  }
  // Slab-top node nearest to (x, y).
  Index nearest_top_node(double x, double y) const;
};

SlabPart build_slab_part(const TrackModelParams& p, double foot_width);

}  // namespace rw::mesh
