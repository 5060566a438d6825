# rw_checkpoint: checkpoint files (header, checksums, atomic writes, the last two kept),
# the solver snapshot of a Domain and its contact interfaces, and clean interruption
# by SIGINT / SIGTERM (README.md).
add_library(rw_checkpoint
  checkpoint_file.cpp
  interrupt.cpp
  solver_snapshot.cpp
)
target_include_directories(rw_checkpoint PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(rw_checkpoint PUBLIC rw_contact PRIVATE railweld_flags)
target_compile_options(rw_checkpoint PRIVATE -Wno-psabi)  # hex_geometry.hpp's VecD, via the contact headers
