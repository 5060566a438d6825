# Throughput benchmarks (Google Benchmark): build/bin/railweld-bench.
find_package(benchmark REQUIRED)
add_executable(railweld-bench
  bench_kernels.cpp    # kernels/: element kernel, whole step (BM_Step, element_updates_per_s)
  bench_contact.cpp    # kernels/contact/: search and penalty forces on a wheel/rail-like mesh
  mesh_generation.cpp  # mesh/: track model generation per preset
  render_bench.cpp     # render/: contour frame, section cut, PNG/GIF output
  pictures_bench.cpp   # cases/pictures/: a run's contour frames and animation on the coarse mesh
)
target_link_libraries(railweld-bench PRIVATE railweld_flags benchmark::benchmark_main OpenMP::OpenMP_CXX
  rw_kernels rw_contact rw_mesh rw_render rw_render_testsupport rw_pictures rw_pictures_testsupport)
