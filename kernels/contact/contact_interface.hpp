// ContactInterface: frictional node-to-surface penalty contact between two bodies'
// surfaces a and b, plugged into Domain::step as a ForceContributor (README.md).
//  - Slave nodes of one surface against the triangulated faces of the other, in both
//    directions with weight 1/2 each (or a on b only, weight 1). Gap = signed distance
//    to the closest point of the master surface (double precision), normal = its
//    gradient (the face normal inside a triangle, the direction to the closest point
//    on an edge or corner, signed by the pseudo-normal); none beside the surface's
//    boundary (more than 3 degrees off the boundary face's normal).
//  - Normal force k |g| for g < 0, k = weight * penalty_factor * (K A / V) * A_s [N/m]:
//    K, A, V of the master face and its element, A_s the slave's tributary area (for a
//    slave face as large as the master's, K A^2 / V). Coulomb friction: elastic stick
//    spring k_t = ratio * k with return mapping onto mu * k |g|; the tangential force is
//    kept per slave node.
//  - Candidates come from ContactSearch (Embree) within search_radius; a new search
//    runs when the displacement bound since the last one (sum over steps of the
//    largest node speed of each surface times the step) plus the deepest
//    penetration reaches the radius, so no node reaches an unlisted face between
//    searches.
// Units SI. Borrows the Domain (read: inertial masses, node count) and must outlive
// the steps it takes part in; owns its surfaces, searches and state. Nothing is
// allocated per step once the candidate buffers have grown to their working size (but
// for one small block inside Embree's commit at each BVH update, i.e. per search).
// Call scanPenetration after Domain::finalize, before the first step.
#pragma once

#include "kernels/contact/contact_search.hpp"
#include "kernels/contact/surface_topology.hpp"
#include "kernels/domain.hpp"
#include "kernels/force_contributor.hpp"

#include <array>
#include <cstdint>
#include <limits>
#include <memory>
#include <span>
#include <string>
#include <vector>

namespace rw {

struct ContactParams {
  double penalty_factor = 3.0;          // f in k = f (K A / V) A_s, > 0 (README.md: choice of the default)
  double friction = 0.3;                // Coulomb coefficient mu, >= 0
  double stick_stiffness_ratio = 1.0;   // k_t / k, > 0
  double search_radius = 0.0;           // [m] > 0; 0 = half the shortest edge of the two surfaces
  bool both_directions = true;          // false: a's nodes on b's faces only
  BvhUpdate bvh_a = BvhUpdate::kRefit;  // how the BVH of a's faces follows them (README.md: measured)
  BvhUpdate bvh_b = BvhUpdate::kRefit;
};

using ContactVec = std::array<double, 3>;

// The state of the last add_forces call (t_n).
struct ContactOutput {
  double time = 0.0;                          // t_n [s]
  std::array<ContactVec, 2> normal_force{};   // on body a [0] and b [1] [N]
  std::array<ContactVec, 2> tangential_force{};
  double area = 0.0;                          // sum of weight * tributary area of slaves in contact [m^2]
  std::int32_t active = 0;                    // slave nodes in contact (both directions)
  double max_penetration = 0.0;               // deepest -g [m]
  double mean_penetration = 0.0;              // mean -g over slaves in contact [m]
  std::int32_t max_penetration_node = -1;
  double penalty_energy = 0.0;                // sum 1/2 k g^2 [J]
  double stick_energy = 0.0;                  // sum |F_t|^2 / (2 k_t) [J]
  double friction_dissipation = 0.0;          // cumulative [J]
  std::int64_t searches = 0;                  // searches so far
  std::int32_t steps_since_search = 0;
  double travel = 0.0;                        // displacement bound since the last search [m]
};

// Slave nodes inside the other body at a scan (before the run).
struct PenetrationReport {
  std::int32_t count = 0;
  double max_depth = 0.0;            // [m]
  std::int32_t node = -1;            // the deepest node
  ContactVec position{};             // its position [m]
  std::int32_t surface = -1;         // 0: the node is on a, 1: on b
  std::int32_t face = -1;            // the face of the other surface it is under
  std::string describe() const;      // one line for logs
};

class ContactInterface : public ForceContributor {
 public:
  ContactInterface(const Domain& domain, const ContactSurface& a, const ContactSurface& b, ContactParams params);
  ~ContactInterface() override;

  std::string name() const override;
  void add_forces(NodeState& nodes, double t, double dt) override;
  ContributorEnergy energy() const override;
  // 2 / sqrt(k_max (1/m_slave + 1/m_master)) over the candidate pairs of the last
  // search, k_max = max(1, ratio) * f (K A / V) A_s, inertial masses of the Domain
  // (m_master: the lightest corner of the face).
  double critical_dt() const override;

  const ContactOutput& output() const { return out_; }
  // Contact pressure at the surface nodes [Pa] (normal force of the last step at a node,
  // as slave and as master corner, over its tributary area); 0 elsewhere. p.size() = node count.
  void nodalPressure(std::span<double> p) const;
  // Searches at the current positions and reports slaves already inside (no forces, no
  // state change other than the candidate lists). After Domain::finalize it also sets
  // critical_dt(), which Domain::step reads before the first add_forces: call it then,
  // before the first step.
  PenetrationReport scanPenetration(const NodeState& nodes);

  const ContactParams& params() const { return params_; }
  double searchRadius() const { return radius_; }
  const SurfaceTopology& surface(int i) const { return i == 0 ? a_ : b_; }

 private:
  // contact_state_io.cpp: reads and writes the evolving state for snapshots.
  template <class Io>
  friend void visitState(Io& io, ContactInterface& c);

  struct Pass;
  void search(const NodeState& nodes);
  void updateCriticalDt();
  double maxSpeed(const NodeState& nodes, const SurfaceTopology& s) const;

  const Domain& domain_;
  ContactParams params_;
  SurfaceTopology a_, b_;
  std::unique_ptr<ContactSearch> search_a_, search_b_;  // over a's and b's faces
  std::vector<std::unique_ptr<Pass>> passes_;           // a on b, then b on a
  double radius_ = 0.0;
  double dt_crit_ = std::numeric_limits<double>::infinity();
  double t_last_ = 0.0;
  bool started_ = false;
  ContactOutput out_;
};

}  // namespace rw
