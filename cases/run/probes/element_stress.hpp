// Element-level reads of the Domain for the probes: von Mises stress of every mesh
// element (one-point Cauchy stress, Pa) into a borrowed span indexed by mesh element
// id, the body name of an element (its mesh part: "rail", "wheel", "slab", "weld"),
// and an element's current centroid. Read-only on the model.
#pragma once

#include "cases/assembly/track_model.hpp"

#include <array>
#include <cstdint>
#include <span>
#include <string>

namespace rw {

double von_mises(double sxx, double syy, double szz, double sxy, double syz, double szx);

// vm.size() == mesh element count.
void element_von_mises(const TrackModel& m, std::span<double> vm);

const std::string& element_body(const TrackModel& m, std::int32_t element);
bool is_steel_body(const TrackModel& m, std::int32_t element);  // wheel, rail or weld

std::array<double, 3> element_centroid(const TrackModel& m, std::int32_t element);            // current
std::array<double, 3> element_reference_centroid(const TrackModel& m, std::int32_t element);  // mesh

}  // namespace rw
