# Resource estimate: checkpoint and field-frame sizes against the real writers,
# memory against the allocator, refusals.
add_executable(test_resources test_case_resources.cpp test_resource_estimate.cpp)
target_link_libraries(test_resources PRIVATE railweld_flags rw_resources rw_checkpoint rw_output GTest::gtest_main
  OpenMP::OpenMP_CXX)
target_compile_options(test_resources PRIVATE -Wno-psabi)  # hex_geometry.hpp's VecD, as in rw_kernels
gtest_discover_tests(test_resources DISCOVERY_TIMEOUT 60)
