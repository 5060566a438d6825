// PartMesh: the mesh of one body (rail with its weld band, wheel, slab) before the
// parts are joined into a TrackModelMesh: nodes and hexes (with their part and
// material) in the part's own numbering order, and named faces / node sets in local
// ids. Internal to rw_mesh.
#pragma once

#include "mesh/track_model_mesh.hpp"

#include <array>
#include <map>
#include <string>
#include <vector>

namespace rw::mesh {

struct NamedFace {
  Index element;
  std::array<Index, 4> nodes;  // any order; made outward when the parts are joined
};

struct PartMesh {
  std::vector<double> x, y, z;
  std::vector<Index> hex;  // 8 per element, local node ids
  std::vector<Index> part, material;
  std::map<std::string, std::vector<NamedFace>> faces;
  std::map<std::string, std::vector<Index>> node_sets;

  Index add_node(double px, double py, double pz) {
    x.push_back(px);
    y.push_back(py);
    z.push_back(pz);
    return static_cast<Index>(x.size() - 1);
  }
  Index add_hex(const std::array<Index, 8>& n, Index prt, Index mat) {
    hex.insert(hex.end(), n.begin(), n.end());
    part.push_back(prt);
    material.push_back(mat);
    return static_cast<Index>(part.size() - 1);
  }
};

}  // namespace rw::mesh
