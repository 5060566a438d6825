// The mesh generator's parameters for a resolved case: one place that maps the case
// schema (CaseConfig, schema units) onto rw::mesh::TrackModelParams (SI). The rail is
// centred on the weld (x in [-L/2, L/2]); the mesh preset's extra sizes (path,
// section, slab, fine depth) come from mesh.preset and the stated contact and coarse
// sizes override it; weld depths mm -> m; CSV profiles become the mesh's measured
// crown / tread / weld points. A static run meshes a 1 mm rolling path at start_x_m.
#pragma once

#include "cases/config/case_config.hpp"
#include "mesh/params.hpp"

namespace rw {

mesh::TrackModelParams track_model_params(const CaseConfig& c);

}  // namespace rw
