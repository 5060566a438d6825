# rw_kernels: the numeric solver core. Eigen and OpenMP only: no Embree, no GL.
add_library(rw_kernels
  build_info.cpp
  checksum.cpp
  constraints.cpp
  domain.cpp
  energy_ledger.cpp
  force_contributor.cpp
  hex_block.cpp
  hex_forces.cpp
  material.cpp
  node_corner_list.cpp
  node_update.cpp
  rigid_body.cpp
  springs.cpp
  state_io.cpp
  step_status.cpp
)
target_include_directories(rw_kernels PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(rw_kernels PRIVATE railweld_flags OpenMP::OpenMP_CXX Eigen3::Eigen)
# -fno-math-errno: sqrt becomes one instruction (errno is never read); -Wno-psabi: the
# 64-byte VecD lanes (simd.hpp) change the ABI of internal functions without AVX-512 —
# PUBLIC, because every target that includes kernels/hex_geometry.hpp gets the same note.
target_compile_options(rw_kernels PRIVATE -fno-math-errno PUBLIC -Wno-psabi)
target_compile_definitions(rw_kernels PRIVATE
  RAILWELD_BUILD_TYPE="${CMAKE_BUILD_TYPE}$<$<BOOL:${RAILWELD_SANITIZE}>:+ASan+UBSan>"
  RAILWELD_ARCH_FLAG="-march=${RAILWELD_ARCH}")
# The element kernel is written on explicit 8-lane vectors (simd.hpp); the node loops
# rely on the auto-vectorizer: cmake -DRAILWELD_VEC_REPORT=ON prints what it did.
option(RAILWELD_VEC_REPORT "Print -fopt-info-vec-optimized for the kernels' hot loops" OFF)
if(RAILWELD_VEC_REPORT)
  set_source_files_properties(hex_forces.cpp node_update.cpp PROPERTIES COMPILE_OPTIONS "-fopt-info-vec-optimized")
endif()
add_subdirectory(contact)
