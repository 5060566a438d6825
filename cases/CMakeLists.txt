# rw_cases: everything that turns a case into results. config/: the case
# schema, its TOML loader, the resolved-case writers, the sweep file (toml++);
# assembly/: case -> mesh parameters -> Domain + contact; contact_report/: the static
# contact patch against Hertz.
add_library(rw_cases
  assembly/hex_faces.cpp
  assembly/track_model.cpp
  assembly/track_model_params.cpp
  config/case_loader.cpp
  config/case_writer.cpp
  config/cross_checks.cpp
  config/csv_inputs.cpp
  config/key_docs.cpp
  config/mesh_presets.cpp
  config/report_windows.cpp
  config/schema.cpp
  config/suggest.cpp
  config/sweep.cpp
  config/text_file.cpp
  config/toml_convert.cpp
  contact_report/contact_patch.cpp
  contact_report/contact_report.cpp
  contact_report/hertz_reference.cpp
  run/settling.cpp
)
target_include_directories(rw_cases PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(rw_cases PUBLIC rw_mesh rw_contact rw_kernels PRIVATE railweld_flags tomlplusplus::tomlplusplus)

# The railweld command line and everything that turns a case into results.
add_subdirectory(output)
add_executable(railweld
  cli/main.cpp
  cli/options.cpp
)
target_link_libraries(railweld PRIVATE railweld_flags rw_kernels rw_cases)
target_compile_definitions(railweld PRIVATE RAILWELD_VERSION="${PROJECT_VERSION}")
