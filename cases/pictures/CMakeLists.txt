# rw_pictures: a run folder turned into pictures (VTU/PVD reader, scenes from the
# hex mesh, contour images, sections, animation, force plots) and `railweld render`.
add_library(rw_pictures
  force_history_plot.cpp
  hex_fields.cpp
  json_reader.cpp
  picture_scene.cpp
  render_command.cpp
  run_folder.cpp
  run_pictures.cpp
  vtu_reader.cpp
)
target_include_directories(rw_pictures PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(rw_pictures PUBLIC rw_cases rw_render rw_mesh PRIVATE railweld_flags)
target_link_libraries(railweld PRIVATE rw_pictures)
