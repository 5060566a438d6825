// Picture benchmarks on a run folder the size of the coarse demo: the coarse
// track model mesh (mesh/, default case: 73k nodes, 58k hexahedra) with the
// analytic fields of tests/pictures/synthetic_run.hpp, 40 field outputs.
// BM_ReadFieldVtu: one field file read; BM_RunMesh: boundary surfaces, volumes
// and edges of the mesh (once per run); BM_PictureFrame/<view>: one 1600x900
// contour frame from a loaded file (nodal averaging, rigid-motion split,
// section cut, GL draw, overlays) plus PNG encoding; BM_Animation40: the whole
// `railweld render RUN --view animation` (40 files read twice: colour scale,
// then frames; 40 PNGs and the GIF).
// Run: build/bin/railweld-bench --benchmark_filter='Picture|FieldVtu|RunMesh|Animation40' --benchmark_repetitions=3
#include "cases/pictures/picture_scene.hpp"
#include "cases/pictures/run_folder.hpp"
#include "cases/pictures/run_pictures.hpp"
#include "mesh/build_track_model.hpp"
#include "render/png_io.hpp"
#include "tests/pictures/synthetic_run.hpp"

#include <benchmark/benchmark.h>

namespace {

using namespace rw;
using namespace rw::pictures;

struct CoarseRun {
  std::filesystem::path dir;
  RunFolder run;
  std::size_t cells = 0;

  CoarseRun() {
    mesh::TrackModelParams p;
    p.mesh = mesh::mesh_preset("coarse");
    p.run.start_x_m = -0.2;
    const mesh::TrackModelMesh m = mesh::build_track_model_mesh(p);
    test::SyntheticMesh s;
    s.x = m.x;
    s.y = m.y;
    s.z = m.z;
    s.hex = m.hex;
    s.part = m.part;
    s.wheel_radius = m.wheel.rolling_radius;
    s.wheel_x0 = m.wheel.centre[0];
    s.wheel_z = m.wheel.centre[2];
    s.contact_y = m.wheel.contact_point[1];
    s.rail_top_z = m.wheel.contact_point[2];
    cells = m.element_count();
    test::SyntheticRun r;
    r.frames = 40;
    r.width = 1600;
    r.height = 900;
    dir = test::fresh_temp_dir("bench_coarse_run");
    test::write_synthetic_run(dir, s, r);
    run = open_run_folder(dir);
  }
};

CoarseRun& coarse() {
  static CoarseRun r;
  return r;
}

void BM_ReadFieldVtu(benchmark::State& state) {
  const auto& file = coarse().run.fields[20].file;
  for (auto _ : state) benchmark::DoNotOptimize(read_vtu(file));
  state.counters["cells"] = static_cast<double>(coarse().cells);
}
BENCHMARK(BM_ReadFieldVtu)->Unit(benchmark::kMillisecond);

void BM_RunMesh(benchmark::State& state) {
  const VtuMesh file = read_vtu(coarse().run.fields[20].file);
  for (auto _ : state) benchmark::DoNotOptimize(RunMesh(file, false));
}
BENCHMARK(BM_RunMesh)->Unit(benchmark::kMillisecond);

void BM_PictureFrame(benchmark::State& state) {
  const View view = all_views()[static_cast<std::size_t>(state.range(0))];
  const VtuMesh file = read_vtu(coarse().run.fields[20].file);
  const RunMesh mesh(file, false);
  SurfaceRenderer renderer;
  Font font = Font::load_default();
  PictureSpec spec;
  spec.view = view;
  spec.scale_max = 500e6;
  spec.title = {"coarse synthetic", "", 330.0, 0.2, 0.0, 0.0};
  for (auto _ : state) {
    const FrameFields f = prepare_frame(mesh, file, PictureField::kVonMises, 1.0);
    benchmark::DoNotOptimize(encode_png(render_picture(renderer, font, mesh, f, spec)));
  }
  state.SetLabel(view_name(view));
}
BENCHMARK(BM_PictureFrame)->DenseRange(0, 3)->Unit(benchmark::kMillisecond);

void BM_Animation40(benchmark::State& state) {
  PictureRequest req;
  req.product = Product::kAnimation;
  const std::filesystem::path out = test::fresh_temp_dir("bench_animation");
  for (auto _ : state) benchmark::DoNotOptimize(write_run_pictures(coarse().dir, std::nullopt, req, out));
}
BENCHMARK(BM_Animation40)->Unit(benchmark::kSecond)->Iterations(1);

}  // namespace
