# rw_sweep: `railweld sweep` — the runs as child processes, their results
# (sweep.csv, fit.json), the fitted law (Eigen QR), the grinding rule, the
# sweep's pictures and report.md / report.html.
add_library(rw_sweep
  grinding.cpp
  json_text.cpp
  law_fit.cpp
  process_pool.cpp
  report_doc.cpp
  run_results.cpp
  sweep_command.cpp
  sweep_pictures.cpp
  sweep_report.cpp
  sweep_runner.cpp
)
target_include_directories(rw_sweep PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(rw_sweep PUBLIC rw_pictures rw_cases rw_render PRIVATE railweld_flags Eigen3::Eigen)
target_link_libraries(railweld PRIVATE rw_sweep)
