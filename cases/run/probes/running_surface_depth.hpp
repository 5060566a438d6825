// Depth of an element's centroid below its body's running surface, in the reference
// configuration (cases/README.md "Definitions"): rail and weld below the rail-top
// surface node nearest in (x, y); wheel radially inside the tread node nearest in
// (y, angle about the axle). Slab elements: below the rail top likewise. [m]
#pragma once

#include "cases/assembly/track_model.hpp"

#include <cstdint>

namespace rw {

double running_surface_depth_m(const TrackModel& m, std::int32_t element);

}  // namespace rw
