// SectionSizing: element sizes of a cross-section mesh (rail or wheel) [m].
#pragma once

#include "mesh/grading.hpp"

namespace rw::mesh {

struct SectionSizing {
  double fine;        // size in the fine band at the running surface
  double max;         // largest size in the section
  double ratio;       // grading ratio
  double band_lo, band_hi;  // lateral range of the fine band (section coordinate)
  double contact;     // lateral position of the contact line (a node is placed there)
  double fine_depth;  // depth kept at `fine` below the running surface in the band
  // Rows under the running surface from the surface down (surface_layer), as wanted:
  // the mesher fits them to the section (SurfaceLayer::fitted) and keeps the fitted
  // sizes in the head centre (rail) and at the front face (wheel).
  SurfaceLayer layer;
};

}  // namespace rw::mesh
