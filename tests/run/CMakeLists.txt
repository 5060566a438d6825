# test_run: settling, rolling, run outputs and the run command (cases/run, cases/output).
find_package(Python3 COMPONENTS Interpreter)
add_executable(test_run
  test_output_folder.cpp
  test_restart.cpp
  test_run_command.cpp
  test_settling.cpp
)
target_link_libraries(test_run PRIVATE railweld_flags rw_run Eigen3::Eigen GTest::gtest_main)
target_compile_definitions(test_run PRIVATE
  RAILWELD_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  RAILWELD_BIN="$<TARGET_FILE:railweld>"
  RAILWELD_TEST_TMP="${CMAKE_CURRENT_BINARY_DIR}/tmp"
  CHECK_RUN_PY="${CMAKE_CURRENT_SOURCE_DIR}/check_run.py")
add_dependencies(test_run railweld)
gtest_discover_tests(test_run DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 1800)
