# rw_output: generic output writers (VTU for hex meshes and fields, atomic file writes).
add_library(rw_output vtu_writer.cpp atomic_file.cpp)
target_include_directories(rw_output PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(rw_output PRIVATE railweld_flags)
