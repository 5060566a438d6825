// Synthetic run folders for the picture tests and the render benchmark:
// what `railweld run` writes (run_layout.hpp), made from a fixed hex mesh and
// analytic fields — no solver. The wheel rolls rigidly from x_start to x_end
// (translation + rotation about its axle) with a small flattening at the
// contact; the rail sags in a bell-shaped basin under it; von Mises is a
// Hertz-like bump peaking 3 mm under the contact in rail and wheel, plus a
// residual band in the weld metal once the wheel has passed; the contact
// pressure is a half-ellipsoid around the contact point. The force history
// has a P1-like peak near the weld, a P2-like hump after it and a dip.
#pragma once

#include "cases/config/case_config.hpp"

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace rw::test {

struct SyntheticMesh {
  std::vector<double> x, y, z;     // [n] reference node coordinates [m]
  std::vector<std::int32_t> hex;   // [8e] VTK order
  std::vector<std::int32_t> part;  // [e] rail 0, wheel 1, slab 2, weld 3
  double wheel_radius = 0.43;      // [m]
  double wheel_x0 = 0;             // wheel centre x in the reference mesh [m]
  double wheel_z = 0;              // wheel centre z [m]
  double contact_y = 0;            // contact line [m]
  double rail_top_z = 0;           // running surface [m]
};

// ~8000 cells: rail block (graded toward the top) with a weld band, slab
// block, and a wheel rim ring of radius 0.43 m, wheel centred at x = -0.2.
SyntheticMesh make_small_track_mesh();

struct SyntheticRun {
  int frames = 9;
  double x_start = -0.2, x_end = 0.2;
  int width = 320, height = 240;
  bool animation = true;
  double deformation_scale = 1.0;
  bool static_run = false;  // run.mode = "static" (use frames = 1)
};

// The case written as DIR/case.toml (also returned): name "synthetic",
// 300 km/h, standard weld 0.2 mm, images at x = -0.1, 0, 0.15.
CaseConfig synthetic_case(const SyntheticRun& run);

// A fresh empty folder NAME inside this process's own temporary folder
// (TMPDIR/railweld_pictures_PID, removed when the process exits), so tests
// running in parallel processes never share files.
std::filesystem::path fresh_temp_dir(const std::string& name);

// Writes DIR/case.toml, history.csv, summary.json, fields.pvd, fields/*.vtu.
void write_synthetic_run(const std::filesystem::path& dir, const SyntheticMesh& mesh, const SyntheticRun& run);

}  // namespace rw::test
