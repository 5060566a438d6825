# Checkpoint tests: bitwise restart of Domain + contact, the checkpoint file and its
# store, interruption signals and an interrupted, resumed run loop.
add_executable(test_checkpoint
  test_checkpoint_file.cpp
  test_interrupt.cpp
  test_interrupted_run.cpp
  test_state_io.cpp
)
target_link_libraries(test_checkpoint PRIVATE railweld_flags rw_checkpoint GTest::gtest_main OpenMP::OpenMP_CXX)
target_compile_options(test_checkpoint PRIVATE -Wno-psabi)  # hex_geometry.hpp's VecD, as in rw_kernels
gtest_discover_tests(test_checkpoint DISCOVERY_TIMEOUT 60)
