// ContactSearch: candidate master faces for slave nodes, the one part of railweld
// that talks to Embree (rw_contact_search). The master surface is a borrowed list of
// quads (node ids; each split into two triangles, contact_geometry.hpp) over the
// NodeState positions; the scene holds single-precision copies of the positions,
// used only to cull. A face is a candidate of a slave when the distance from the
// slave to one of its two triangles, computed in double from NodeState, is <= the
// radius; each slave's list is ascending by face id, so results do not depend on the
// BVH, the thread count or the traversal order.
// Use: update(nodes) after positions change (serial: commits the scene), then
// query(nodes, ...) with the same positions (parallel under OpenMP inside).
#pragma once

#include "kernels/contact/contact_geometry.hpp"
#include "kernels/node_state.hpp"

#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <vector>

namespace rw {

// How the BVH follows moving vertices: refit the boxes of the existing tree (scene
// quality LOW, geometry REFIT) or build a new tree (quality LOW, the fast builder).
// Refit measured 2-4x faster per search on the rail top and on the wheel tread turning
// through 0.6 of a turn (kernels/contact/README.md).
enum class BvhUpdate { kRefit, kRebuild };

// Candidate lists in CSR form: faces of slave i are face[offset[i] .. offset[i+1]).
struct ContactCandidates {
  std::vector<std::int32_t> offset;
  std::vector<std::int32_t> face;
};

// The Embree version this search was built with ("3.13.5"), for `railweld info`.
std::string embreeVersion();

class ContactSearch {
 public:
  // quads: borrowed, outlives the search; every node id in [0, node_count). Throws
  // std::invalid_argument on an empty list or a bad id; std::runtime_error when
  // Embree fails.
  ContactSearch(std::span<const contact::Quad> quads, std::size_t node_count, BvhUpdate mode);
  ~ContactSearch();
  ContactSearch(const ContactSearch&) = delete;
  ContactSearch& operator=(const ContactSearch&) = delete;

  // Packs the surface's node positions into the float vertex buffer and refits or
  // rebuilds the BVH. Serial.
  void update(const NodeState& nodes);
  // For each slave node id, its candidate faces within radius [m] (>= 0) at the
  // positions of the last update. Grows `out` only when it is too small.
  void query(const NodeState& nodes, std::span<const std::int32_t> slaves, double radius, ContactCandidates& out);

  std::size_t faceCount() const;
  BvhUpdate mode() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace rw
