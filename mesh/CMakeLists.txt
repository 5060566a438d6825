# rw_mesh: rail/wheel profiles, graded hex meshing, sets, surfaces, the weld shape.
# Eigen only; knows nothing of the solver.
add_library(rw_mesh
  build_track_model.cpp
  fasteners.cpp
  mesh_arrays.cpp
  grading.cpp
  hex_geometry.cpp
  mesh_summary.cpp
  params.cpp
  path2d.cpp
  placement.cpp
  quality.cpp
  rail_part.cpp
  rail_profile.cpp
  skin_triangle.cpp
  rail_section_mesh.cpp
  section_levels.cpp
  section_mesh.cpp
  slab_part.cpp
  spline.cpp
  surfaces.cpp
  swept_part.cpp
  transition_templates.cpp
  sweep_levels.cpp
  weld_shape.cpp
  wheel_part.cpp
  wheel_profile.cpp
  wheel_section_mesh.cpp
)
target_include_directories(rw_mesh PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(rw_mesh PUBLIC Eigen3::Eigen PRIVATE railweld_flags)
