// Field output of a run folder (cases/pictures/run_layout.hpp): fields/fNNNN.vtu for
// the current state of the mesh nodes and elements (Points = reference positions;
// point data displacement, velocity, contact_pressure; cell data von_mises,
// plastic_strain, part, material), appended to RunState::fields, and fields.pvd
// listing them with their times (t since the start of rolling, as history.csv).
// Both written atomically. Uses RunState's scratch buffers; reads the model.
#pragma once

#include "cases/run/run_state.hpp"

#include <filesystem>

namespace rw::output {

void write_field_output(RunState& s, const std::filesystem::path& dir, double t_s);
void write_fields_index(const RunState& s, const std::filesystem::path& dir);

}  // namespace rw::output
