# test_validation: whole-model validation runs of shipped cases against references
# nobody here wrote (cases/validation/). Label "validation": each test assembles and
# settles a full track model: skipped unless RAILWELD_VALIDATION=1 (tens of minutes).
add_executable(test_validation
  test_contact_report.cpp
  test_hertz_track.cpp
)
target_link_libraries(test_validation PRIVATE railweld_flags rw_cases GTest::gtest_main)
target_compile_definitions(test_validation PRIVATE RAILWELD_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(test_validation PROPERTIES LABELS validation TIMEOUT 900 DISCOVERY_TIMEOUT 60)
