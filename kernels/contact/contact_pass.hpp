// ContactInterface::Pass: the state of one contact direction (the slave nodes of
// one surface against the faces of the other), private to ContactInterface; shared
// by its forces (contact_interface.cpp) and its snapshot (contact_state_io.cpp).
// Owning its buffers; the surfaces and the search are the interface's.
#pragma once

#include "kernels/contact/contact_interface.hpp"

#include <cstdint>
#include <vector>

namespace rw {

// One direction: the slave nodes of one surface against the faces of the other.
struct ContactInterface::Pass {
  const SurfaceTopology* slave;
  const SurfaceTopology* master;
  ContactSearch* search;
  int slave_body;  // 0: a, 1: b
  double weight;
  ContactCandidates cand;          // per slave local index
  std::vector<std::int32_t> near;  // slaves with candidates, ascending
  std::vector<double> ft;          // stored tangential force on each slave, 3 per slave [N]
  std::vector<double> et;          // its elastic energy [J]
  struct Result {
    bool active = false;
    std::int32_t tri = -1;
    double w[3] = {0, 0, 0};
    double g = 0.0, fn = 0.0, k = 0.0, dissipated = 0.0;
    double n[3] = {0, 0, 0};
  };
  std::vector<Result> res;         // last evaluation, per slave local index (valid on near)
  double released = 0.0;           // stick energy of slaves dropped by a search, not yet booked [J]
};

}  // namespace rw
