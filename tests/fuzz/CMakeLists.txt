# test_fuzz: the saved fuzz inputs (regressions/TARGET/) replayed through the
# parser contracts, in this build. fuzz.parsers: the libFuzzer run itself, a
# separate clang build (clang/) made and run by run_fuzz.sh, RAILWELD_FUZZ_SECONDS
# per target (default 60, two at a time: about 4-6 minutes with the build).
add_executable(test_fuzz
  case_targets.cpp
  contract.cpp
  csv_targets.cpp
  fuzz_targets.cpp
  mesh_target.cpp
  sweep_target.cpp
  test_fuzz_regressions.cpp
)
target_link_libraries(test_fuzz PRIVATE railweld_flags rw_cases rw_mesh tomlplusplus::tomlplusplus GTest::gtest_main)
target_compile_definitions(test_fuzz PRIVATE RAILWELD_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(test_fuzz)

add_test(NAME fuzz.parsers COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_fuzz.sh ${CMAKE_CURRENT_BINARY_DIR}/clang-build)
# Both cores. The timeout (fixed when configuring) allows 6 targets two at a time
# for RAILWELD_FUZZ_SECONDS as set then, plus 10 minutes for the clang build.
if(DEFINED ENV{RAILWELD_FUZZ_SECONDS})
  set(fuzz_seconds $ENV{RAILWELD_FUZZ_SECONDS})
else()
  set(fuzz_seconds 60)
endif()
math(EXPR fuzz_timeout "3 * (${fuzz_seconds} + 30) + 600")
set_tests_properties(fuzz.parsers PROPERTIES PROCESSORS 2 TIMEOUT ${fuzz_timeout} LABELS fuzz)
