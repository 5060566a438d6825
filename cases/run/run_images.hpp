// The pictures step of a run, in its own translation unit: cases/pictures/ brings
// render/vec.hpp's rw::Vec3, which clashes with kernels/rigid_body.hpp's, so the
// run driver calls the pictures through this header (no kernels, no render types).
// Writes DIR/images per rw::pictures::write_run_pictures; returns the number of
// files and appends the notes. Throws what write_run_pictures throws.
#pragma once

#include "cases/config/case_config.hpp"

#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

namespace rw {

std::size_t write_run_images(const std::filesystem::path& run_dir, const CaseConfig& c, std::vector<std::string>& notes);

}  // namespace rw
