# test_pictures: cases/pictures/ (VTU reader, field preparation, scenes, the
# run's pictures, `railweld render`) on synthetic run folders; image baselines
# in baselines/ compared with render's regression framework.
add_library(rw_pictures_testsupport STATIC synthetic_run.cpp)
target_include_directories(rw_pictures_testsupport PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(rw_pictures_testsupport PUBLIC rw_pictures rw_output PRIVATE railweld_flags)

add_executable(test_pictures
  ../render/image_regression.cpp
  test_hex_fields.cpp
  test_json_reader.cpp
  test_picture_images.cpp
  test_render_command.cpp
  test_run_folder.cpp
  test_vtu_reader.cpp
)
target_link_libraries(test_pictures PRIVATE railweld_flags rw_pictures rw_pictures_testsupport rw_output
  GTest::gtest_main)
target_compile_definitions(test_pictures PRIVATE
  RAILWELD_BASELINE_DIR="${CMAKE_CURRENT_SOURCE_DIR}/baselines"
  RAILWELD_FAILED_IMAGE_DIR="${CMAKE_CURRENT_BINARY_DIR}/failed"
  RAILWELD_BIN="$<TARGET_FILE:railweld>")
add_dependencies(test_pictures railweld)
gtest_discover_tests(test_pictures DISCOVERY_TIMEOUT 60
  PROPERTIES ENVIRONMENT "LSAN_OPTIONS=suppressions=${PROJECT_SOURCE_DIR}/tests/render/lsan_osmesa.supp")
