// Domain: owner of one model's state (LULESH style): nodes, element blocks, springs,
// rigid bodies, velocity constraints, loads, point masses, gravity, and the buffers
// of the cycle (corner forces, node->corner list, partial sums), all allocated by
// finalize(). step() advances t_n -> t_{n+1} in the order of kernels/README.md.
// Build: fill the public members, call finalize() once, then step(). After finalize,
// only stress/state values, loads, DOF modes and prescribed values, gravity,
// mass_damping and time_step may change. Contributors are borrowed.
#pragma once

#include "kernels/aligned_vector.hpp"
#include "kernels/constraints.hpp"
#include "kernels/energy_ledger.hpp"
#include "kernels/force_contributor.hpp"
#include "kernels/hex_block.hpp"
#include "kernels/node_corner_list.hpp"
#include "kernels/node_state.hpp"
#include "kernels/rigid_body.hpp"
#include "kernels/springs.hpp"
#include "kernels/step_status.hpp"

#include <array>
#include <cstdint>
#include <limits>
#include <span>
#include <vector>

namespace rw {

struct TimeStepControl {
  double safety = 0.9;    // dt = safety * critical dt (> 0)
  double fixed_dt = 0.0;  // > 0: use this step regardless (no stability check)
  double max_dt = std::numeric_limits<double>::infinity();
};

class Domain {
 public:
  NodeState nodes;  // mass: filled by finalize (elements rho V0 / 8 + point masses)
  std::vector<HexBlock> blocks;
  SpringSet springs;
  std::vector<RigidBody> rigid_bodies;  // give each a spec; finalize fills the rest
  std::vector<VelocityConstraint> constraints;
  std::vector<NodalLoad> loads;
  std::vector<PointMass> point_masses;
  std::array<double, 3> gravity{};  // [m/s^2]
  double mass_damping = 0.0;        // alpha [1/s]: force -alpha m v on every node (dynamic relaxation)
  TimeStepControl time_step;

  void addContributor(ForceContributor* c);  // borrowed
  // Validates everything (throws std::invalid_argument with the item and value),
  // computes volumes, lumped masses, rigid body properties, the node->corner list and
  // the critical steps of springs, and allocates all cycle buffers.
  void finalize();
  // One central-difference step. After a failure, further calls throw std::logic_error.
  StepStatus step();

  // Per-node mass scaling for dynamic relaxation: inertial mass = mass * scale
  // (gravity keeps the physical mass, so the static solution does not change; the
  // element time step grows by sqrt of the smallest scale of its nodes). scale > 0,
  // one per node. The kinetic energy and damping use the inertial mass.
  void setMassScale(std::span<const double> scale);
  // Per-node scales that lift every element's stable step to dt_target (1 where it
  // already is), the same for all nodes of a rigid body (its centre of mass stays).
  std::vector<double> massScaleForTimeStep(double dt_target) const;

  EnergyLedger energy() const;
  double time() const { return t_; }
  std::int64_t cycle() const { return cycle_; }
  double lastDt() const { return dt_prev_; }  // t_n - t_{n-1}
  const AlignedVector<double>& inertialMass() const { return inertial_mass_; }
  const NodeCornerList& nodeCornerList() const { return corners_; }
  // Critical (unscaled) time step of springs with the controlling spring, from finalize.
  double springCriticalDt(std::int64_t* spring = nullptr) const;

 private:
  // kernels/state_io.cpp: reads and writes the evolving private state for snapshots.
  template <class Io>
  friend void visitState(Io& io, Domain& d);

  struct BlockChunks {  // per block: element kernel results per chunk
    AlignedVector<double> sums;  // kElemChunkSums per chunk
    std::vector<std::int64_t> dt_elem, bad_elem;
    AlignedVector<double> dt_min;
  };
  struct LoadHistory {
    std::array<double, 3> force{}, pos{};
  };

  void computeElementForces(StepStatus& st, double& dt_crit);
  void updateElementDtFactors();
  double chooseDt(StepStatus& st, double dt_elem, std::int32_t elem_block, std::int64_t elem);
  void applyExternalForces(double dt_avg, double dt_next);
  bool finalized_ = false, failed_ = false;
  double t_ = 0.0, dt_prev_ = 0.0;
  std::int64_t cycle_ = 0;
  std::vector<ForceContributor*> contributors_;
  AlignedVector<double> scale_, inertial_mass_, inv_mass_;
  AlignedVector<double> corner_forces_;  // all blocks, hex_forces.hpp layout
  std::vector<std::size_t> corner_offset_;  // block b's corner slots start here
  NodeCornerList corners_;
  std::vector<BlockChunks> chunks_;
  std::vector<std::vector<std::size_t>> thread_begin_;  // per block: first chunk of each thread, then the count
  AlignedVector<double> node_partials_;
  std::vector<LoadHistory> load_history_;
  std::vector<double> spring_dt_;
  double spring_dt_min_ = std::numeric_limits<double>::infinity();
  std::int64_t spring_dt_id_ = -1;
  // Cumulative ledger terms.
  EnergyLedger ledger_, ledger0_;
  bool have_ledger0_ = false;
  double rigid_reaction_work_ = 0.0;
};

}  // namespace rw
