// Versions of the libraries rw_render was built with and of the GL context it gets
// at run time, for `railweld info`.
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace rw {

// (label, value) rows: OpenGL context (created on the spot; its failure reason
// otherwise), libpng, giflib, FreeType.
std::vector<std::pair<std::string, std::string>> render_build_info();

}  // namespace rw
