#include "render/build_info.hpp"

#include "render/gl_context.hpp"

#include <ft2build.h>
#include FT_FREETYPE_H
#include <gif_lib.h>
#include <png.h>

#include <exception>
#include <string>

namespace rw {

std::vector<std::pair<std::string, std::string>> render_build_info() {
  std::string gl;
  try {
    gl = make_offscreen_gl_context()->description();
  } catch (const std::exception& e) {
    gl = std::string("unavailable: ") + e.what();
  }
  return {
      {"OpenGL", gl},
      {"libpng", PNG_LIBPNG_VER_STRING},
      {"giflib", std::to_string(GIFLIB_MAJOR) + "." + std::to_string(GIFLIB_MINOR) + "." +
                     std::to_string(GIFLIB_RELEASE)},
      {"FreeType", std::to_string(FREETYPE_MAJOR) + "." + std::to_string(FREETYPE_MINOR) + "." +
                       std::to_string(FREETYPE_PATCH)},
  };
}

}  // namespace rw
