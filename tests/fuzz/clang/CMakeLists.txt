# The parser fuzz targets, a standalone clang project (libFuzzer needs clang; the
# main build uses g++): built and run by tests/fuzz/run_fuzz.sh, which CTest calls
# as the test fuzz.parsers. The project's parsers (cases/config/*.cpp) and mesher
# (mesh/*.cpp) are compiled here with coverage instrumentation and ASan + UBSan;
# each target fuzz_NAME runs rw::fuzz::NAME (tests/fuzz/fuzz_targets.hpp).
# Build-tree outputs: seeds/NAME/ (seed corpus: the shipped cases and CSVs, the
# --set and mesh seeds written by make_seeds), seeds/schema.dict.
cmake_minimum_required(VERSION 3.25)
project(railweld_fuzz LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "the fuzz targets need clang (libFuzzer); configure with -DCMAKE_CXX_COMPILER=clang++")
endif()

get_filename_component(RW_ROOT "${CMAKE_CURRENT_SOURCE_DIR}/../../.." ABSOLUTE)
set(FUZZ_DIR "${RW_ROOT}/tests/fuzz")
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(tomlplusplus 3 REQUIRED)

set(SANITIZERS -fsanitize=address,undefined -fno-sanitize-recover=all)
file(GLOB RW_SOURCES CONFIGURE_DEPENDS "${RW_ROOT}/cases/config/*.cpp" "${RW_ROOT}/mesh/*.cpp")
add_library(rw_fuzz_code OBJECT ${RW_SOURCES}
  ${FUZZ_DIR}/case_targets.cpp
  ${FUZZ_DIR}/contract.cpp
  ${FUZZ_DIR}/csv_targets.cpp
  ${FUZZ_DIR}/fuzz_targets.cpp
  ${FUZZ_DIR}/mesh_target.cpp
  ${FUZZ_DIR}/sweep_target.cpp
)
target_include_directories(rw_fuzz_code PUBLIC ${RW_ROOT})
target_compile_definitions(rw_fuzz_code PUBLIC RAILWELD_SOURCE_DIR="${RW_ROOT}")
target_compile_options(rw_fuzz_code PUBLIC -O1 -gline-tables-only -fno-omit-frame-pointer -Wall -Wextra
  ${SANITIZERS} -fsanitize=fuzzer-no-link)
target_link_libraries(rw_fuzz_code PUBLIC Eigen3::Eigen tomlplusplus::tomlplusplus)

set(RW_FUZZ_TARGETS case_toml set_argument sweep_toml profile_csv weld_csv mesh_profiles)
foreach(t IN LISTS RW_FUZZ_TARGETS)
  add_executable(fuzz_${t} ${FUZZ_DIR}/libfuzzer_entry.cpp)
  target_compile_definitions(fuzz_${t} PRIVATE RW_FUZZ_TARGET="${t}")
  target_link_libraries(fuzz_${t} PRIVATE rw_fuzz_code)
  target_link_options(fuzz_${t} PRIVATE -fsanitize=fuzzer,address,undefined)
endforeach()

# Seed corpus, copied from the source tree at build time (not kept in the repo).
add_executable(make_seeds make_seeds.cpp)
target_link_libraries(make_seeds PRIVATE rw_fuzz_code)
target_link_options(make_seeds PRIVATE -fsanitize=fuzzer-no-link,address,undefined)
set(SEEDS "${CMAKE_BINARY_DIR}/seeds")
file(GLOB CASE_SEEDS CONFIGURE_DEPENDS "${RW_ROOT}/cases/*.toml" "${RW_ROOT}/cases/validation/*.toml"
  "${RW_ROOT}/tests/cases/bad/*.toml")
list(FILTER CASE_SEEDS EXCLUDE REGEX "/sweep[^/]*\\.toml$")
file(GLOB SWEEP_SEEDS CONFIGURE_DEPENDS "${RW_ROOT}/cases/sweep*.toml" "${RW_ROOT}/tests/cases/bad/sweep*.toml")
file(GLOB CSV_SEEDS CONFIGURE_DEPENDS "${RW_ROOT}/cases/*.csv" "${RW_ROOT}/tests/cases/bad/*.csv")
add_custom_target(seeds ALL
  COMMAND ${CMAKE_COMMAND} -E rm -rf ${SEEDS}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${SEEDS}/case_toml ${SEEDS}/sweep_toml ${SEEDS}/profile_csv
          ${SEEDS}/weld_csv
  COMMAND ${CMAKE_COMMAND} -E copy ${CASE_SEEDS} ${SEEDS}/case_toml
  COMMAND ${CMAKE_COMMAND} -E copy ${SWEEP_SEEDS} ${SEEDS}/sweep_toml
  COMMAND ${CMAKE_COMMAND} -E copy ${CSV_SEEDS} ${SEEDS}/profile_csv
  COMMAND ${CMAKE_COMMAND} -E copy ${CSV_SEEDS} ${SEEDS}/weld_csv
  COMMAND make_seeds ${SEEDS}
  VERBATIM)
