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
  config/message_line.cpp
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
target_link_libraries(railweld PRIVATE railweld_flags rw_kernels rw_contact_search rw_render rw_cases)
target_compile_definitions(railweld PRIVATE RAILWELD_VERSION="${PROJECT_VERSION}")
add_subdirectory(pictures)
add_subdirectory(sweep)
add_subdirectory(checkpoint)
add_subdirectory(resources)

# rw_run: the weld-pass run (rolling driver, probes, run-folder writers).
add_library(rw_run
  output/field_output.cpp
  output/history_csv.cpp
  output/summary_json.cpp
  run/mesh_command.cpp
  run/output_folder.cpp
  run/probes/contact_force_probe.cpp
  run/probes/element_stress.cpp
  run/probes/energy_probe.cpp
  run/probes/force_peaks.cpp
  run/probes/running_surface_depth.cpp
  run/probes/stress_figures.cpp
  run/probes/von_mises_probe.cpp
  run/progress.cpp
  run/run_images.cpp
  run/rolling.cpp
  run/run_case.cpp
  run/run_state_io.cpp
)
target_include_directories(rw_run PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(rw_run PUBLIC rw_cases rw_output rw_pictures rw_checkpoint rw_resources PRIVATE railweld_flags OpenMP::OpenMP_CXX)
target_compile_definitions(rw_run PRIVATE RAILWELD_VERSION="${PROJECT_VERSION}")
target_link_libraries(railweld PRIVATE rw_run)
