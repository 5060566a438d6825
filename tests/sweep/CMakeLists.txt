# test_sweep: cases/sweep/ — the fit, the grinding rule, the process pool and
# runner (with stand_in_run.sh for `railweld run`), the results and report on
# hand-made run folders; check_fit.py compares the fit with numpy.
add_executable(test_sweep
  synthetic_sweep.cpp
  test_grinding.cpp
  test_law_fit.cpp
  test_sweep_cli.cpp
  test_sweep_report.cpp
  test_sweep_runner.cpp
)
target_link_libraries(test_sweep PRIVATE railweld_flags rw_sweep GTest::gtest_main)
target_compile_definitions(test_sweep PRIVATE
  RAILWELD_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  RAILWELD_STAND_IN="${CMAKE_CURRENT_SOURCE_DIR}/stand_in_run.sh"
  RAILWELD_BIN="$<TARGET_FILE:railweld>")
add_dependencies(test_sweep railweld)
gtest_discover_tests(test_sweep DISCOVERY_TIMEOUT 60)

add_executable(sweep_fit_tool sweep_fit_tool.cpp)
target_link_libraries(sweep_fit_tool PRIVATE railweld_flags rw_sweep)
add_test(NAME sweep_fit_matches_numpy
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_fit.py $<TARGET_FILE:sweep_fit_tool>)
