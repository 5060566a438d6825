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
# The settling and end-to-end physics runs take 5-15 minutes each on 2 cores (full
# coarse-mesh settling plus a rolling pass): label "long", run on demand with
# `ctest --test-dir build -L long`; the default suite (scripts/test.sh) skips them.
set(long_tests "Settled.*:RunCommand.StraightRailForceStaysNearStatic:RunCommand.WeldRunSummaryAgreesWithHistory")
gtest_discover_tests(test_run TEST_FILTER "-${long_tests}" DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 1800)
gtest_discover_tests(test_run TEST_FILTER "${long_tests}" DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 3600 LABELS long)
