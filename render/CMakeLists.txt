# rw_render: OSMesa context, contour scenes, PNG/GIF writers, plots.
# Knows nothing of the solver. OSMesa, libpng, giflib, FreeType link PRIVATE.
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)

add_library(rw_render
  animation.cpp
  build_info.cpp
  camera.cpp
  canvas.cpp
  color_map.cpp
  contour_frame.cpp
  contour_plot.cpp
  font.cpp
  force_plot.cpp
  gif_writer.cpp
  gl_context_osmesa.cpp
  grid_field.cpp
  image.cpp
  image_compare.cpp
  legend.cpp
  lighting.cpp
  line_plot.cpp
  mp4_pipe.cpp
  number_format.cpp
  plot_axes.cpp
  png_io.cpp
  section_cut.cpp
  surface_edges.cpp
  surface_mesh.cpp
  surface_plot.cpp
  surface_renderer.cpp
  title_block.cpp
)
target_include_directories(rw_render PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(rw_render PRIVATE railweld_flags PkgConfig::OSMESA PNG::PNG GIF::GIF Freetype::Freetype)
