#include "tests/pictures/synthetic_run.hpp"

#include "cases/config/case_writer.hpp"
#include "cases/output/vtu_writer.hpp"
#include "cases/pictures/run_layout.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <functional>
#include <numbers>
#include <stdexcept>
#include <unistd.h>

namespace rw::test {

namespace fs = std::filesystem;

namespace {

// Tensor-product block of hexes over the coordinate lists, VTK order.
void add_block(SyntheticMesh& m, const std::vector<double>& xs, const std::vector<double>& ys,
               const std::vector<double>& zs, const std::function<int(double xc)>& part_of) {
  const auto base = static_cast<std::int32_t>(m.x.size());
  const int nx = static_cast<int>(xs.size()), ny = static_cast<int>(ys.size());
  for (double z : zs)
    for (double y : ys)
      for (double x : xs) {
        m.x.push_back(x);
        m.y.push_back(y);
        m.z.push_back(z);
      }
  const auto id = [&](int i, int j, int k) { return base + i + nx * (j + ny * k); };
  for (int k = 0; k + 1 < static_cast<int>(zs.size()); ++k)
    for (int j = 0; j + 1 < ny; ++j)
      for (int i = 0; i + 1 < nx; ++i) {
        m.hex.insert(m.hex.end(), {id(i, j, k), id(i + 1, j, k), id(i + 1, j + 1, k), id(i, j + 1, k), id(i, j, k + 1),
                                   id(i + 1, j, k + 1), id(i + 1, j + 1, k + 1), id(i, j + 1, k + 1)});
        m.part.push_back(part_of(0.5 * (xs[i] + xs[i + 1])));
      }
}

std::vector<double> range(double lo, double hi, int n) {
  std::vector<double> v;
  for (int i = 0; i <= n; ++i) v.push_back(lo + (hi - lo) * i / n);
  return v;
}

double bump(double dx, double dy, double dz, double a, double b) {
  return std::exp(-(dx * dx + 0.5 * dz * dz) / (a * a) - dy * dy / (b * b));
}

// The analytic state with the wheel centre at x = xw.
struct State {
  double xw, phi;  // wheel centre x, rolled angle about +y
};

// Removes the process's temporary folder at exit.
struct TempRoot {
  fs::path path = fs::temp_directory_path() / ("railweld_pictures_" + std::to_string(getpid()));
  ~TempRoot() {
    std::error_code ec;
    fs::remove_all(path, ec);
  }
};

}  // namespace

fs::path fresh_temp_dir(const std::string& name) {
  static TempRoot root;
  const fs::path d = root.path / name;
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

SyntheticMesh make_small_track_mesh() {
  SyntheticMesh m;
  m.rail_top_z = 0.176;
  m.contact_y = 0.0;
  const auto rail_part = [](double xc) { return std::fabs(xc) < 0.015 ? 3 : 0; };
  add_block(m, range(-0.3, 0.3, 60), range(-0.035, 0.035, 7),
            {0.0, 0.06, 0.11, 0.14, 0.155, 0.165, 0.170, 0.173, 0.176}, rail_part);
  add_block(m, range(-0.3, 0.3, 30), range(-0.2, 0.2, 4), {-0.23, -0.13, -0.03}, [](double) { return 2; });
  // Wheel rim: a ring of hexes around the axle (along y) through (x0, z0).
  m.wheel_x0 = -0.2;
  m.wheel_z = m.rail_top_z + m.wheel_radius;
  const int nt = 120;
  const std::vector<double> radii{0.33, 0.38, 0.41, 0.42, 0.425, 0.43};
  const std::vector<double> ys = range(-0.035, 0.035, 7);
  const auto base = static_cast<std::int32_t>(m.x.size());
  const int nr = static_cast<int>(radii.size()), ny = static_cast<int>(ys.size());
  for (int t = 0; t < nt; ++t)
    for (int j = 0; j < ny; ++j)
      for (int r = 0; r < nr; ++r) {
        const double a = 2 * std::numbers::pi * t / nt;  // 0 at the bottom, toward +x
        m.x.push_back(m.wheel_x0 + radii[r] * std::sin(a));
        m.y.push_back(ys[j]);
        m.z.push_back(m.wheel_z - radii[r] * std::cos(a));
      }
  const auto id = [&](int t, int j, int r) { return base + r + nr * (j + ny * (t % nt)); };
  for (int t = 0; t < nt; ++t)
    for (int j = 0; j + 1 < ny; ++j)
      for (int r = 0; r + 1 < nr; ++r) {
        // (t, r) counter-clockwise seen from +y... then the +y layer: a positive hexahedron.
        m.hex.insert(m.hex.end(), {id(t, j, r), id(t + 1, j, r), id(t + 1, j, r + 1), id(t, j, r + 1),
                                   id(t, j + 1, r), id(t + 1, j + 1, r), id(t + 1, j + 1, r + 1), id(t, j + 1, r + 1)});
        m.part.push_back(1);
      }
  return m;
}

CaseConfig synthetic_case(const SyntheticRun& run) {
  CaseConfig c;
  c.case_info.name = "synthetic";
  c.run.speed_kmh = 300;
  c.run.start_x_m = run.x_start;
  c.run.end_x_m = run.x_end;
  c.weld.short_wave_depth_mm = 0.2;
  c.output.image_width_px = run.width;
  c.output.image_height_px = run.height;
  c.output.image_before_x_m = -0.1;
  c.output.image_weld_x_m = 0.0;
  c.output.image_after_x_m = 0.15;
  c.output.animation = run.animation;
  c.output.deformation_scale = run.deformation_scale;
  if (run.static_run) c.run.mode = RunMode::kStatic;
  return c;
}

void write_synthetic_run(const fs::path& dir, const SyntheticMesh& m, const SyntheticRun& run) {
  using namespace rw::pictures;
  fs::create_directories(dir / "fields");
  const CaseConfig c = synthetic_case(run);
  std::ofstream(dir / kCaseFile) << case_to_toml(c);
  const double v = c.run.speed_kmh / 3.6;

  // History: 401 rows; P1-like peak at 0.01 m, P2-like hump at 0.12 m, a dip at 0.05 m.
  std::ofstream h(dir / kHistoryFile);
  h << kHistoryTime << "," << kHistoryPosition << ",Fx_N," << kHistoryVerticalForce << "\n";
  std::size_t p1 = 0, p2 = 0, lo = 0;
  std::vector<double> xs, fs_;
  for (int i = 0; i <= 400; ++i) {
    const double x = run.x_start + (run.x_end - run.x_start) * i / 400.0;
    const double f = 70e3 + 40e3 * std::exp(-std::pow((x - 0.01) / 0.01, 2)) +
                     15e3 * std::exp(-std::pow((x - 0.12) / 0.04, 2)) - 20e3 * std::exp(-std::pow((x - 0.05) / 0.015, 2));
    xs.push_back(x);
    fs_.push_back(f);
    char row[128];
    std::snprintf(row, sizeof row, "%.9g,%.9g,%.9g,%.9g\n", (x - run.x_start) / v, x, 0.3 * f, f);
    h << row;
    if (f > fs_[p1] && x < 0.05) p1 = fs_.size() - 1;
    if (f > fs_[p2] && x > 0.08) p2 = fs_.size() - 1;
    if (f < fs_[lo]) lo = fs_.size() - 1;
  }
  if (xs[p2] <= 0.08) p2 = p1;
  std::ofstream s(dir / kSummaryFile);
  char json[512];
  std::snprintf(json, sizeof json,
                "{\n  \"static_wheel_load_kN\": 70.0,\n  \"P1_kN\": %.6g,\n  \"P1_x_m\": %.6g,\n  \"P2_kN\": %.6g,\n"
                "  \"P2_x_m\": %.6g,\n  \"force\": {\"max_kN\": %.6g, \"min_kN\": %.6g, \"min_x_m\": %.6g},\n"
                "  \"case\": {\"name\": \"synthetic\"}\n}\n",
                fs_[p1] * 1e-3, xs[p1], fs_[p2] * 1e-3, xs[p2], fs_[p1] * 1e-3, fs_[lo] * 1e-3, xs[lo]);
  s << json;

  // Field outputs.
  const std::size_t n = m.x.size(), e = m.part.size();
  std::vector<std::uint8_t> wheel_node(n, 0);
  for (std::size_t c2 = 0; c2 < e; ++c2)
    if (m.part[c2] == 1)
      for (int k = 0; k < 8; ++k) wheel_node[static_cast<std::size_t>(m.hex[8 * c2 + k])] = 1;
  std::ofstream pvd(dir / kFieldsIndex);
  pvd << "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"1.0\">\n<Collection>\n";
  for (int k = 0; k < run.frames; ++k) {
    const double xc = run.x_start + (run.x_end - run.x_start) * k / std::max(1, run.frames - 1);
    const double t = (xc - run.x_start) / v;
    const State st{xc, (xc - m.wheel_x0) / m.wheel_radius};  // the wheel centre over the contact x
    std::vector<double> u(3 * n), p(n, 0.0), vm(e), peeq(e, 0.0);
    for (std::size_t i = 0; i < n; ++i) {
      double ux = 0, uz = 0;
      if (wheel_node[i]) {
        // Rigid roll: rotation by phi about +y through the centre, then translation.
        const double rx = m.x[i] - m.wheel_x0, rz = m.z[i] - m.wheel_z;
        const double cx = std::cos(st.phi) * rx + std::sin(st.phi) * rz, cz = -std::sin(st.phi) * rx + std::cos(st.phi) * rz;
        ux = st.xw + cx - m.x[i];  // centre moved from wheel_x0 to xw
        uz = m.wheel_z + cz - m.z[i];
        const double gx = m.x[i] + ux - xc, gz = m.z[i] + uz - m.rail_top_z;  // flattening at the contact
        uz += 5e-5 * std::exp(-(gx * gx + gz * gz) / (0.02 * 0.02));
      } else {
        uz = -3e-4 * std::exp(-std::pow((m.x[i] - xc) / 0.15, 2)) * (m.z[i] > -0.03 ? 1.0 : 0.2);
      }
      u[3 * i] = ux;
      u[3 * i + 2] = uz;
      const double zc = m.z[i] + uz, d = std::hypot(m.x[i] + ux - xc, m.y[i] - m.contact_y);
      if (d < 0.015 && std::fabs(zc - m.rail_top_z) < 2e-3) p[i] = 1.2e9 * std::sqrt(1 - (d / 0.015) * (d / 0.015));
    }
    for (std::size_t c2 = 0; c2 < e; ++c2) {
      double px = 0, py = 0, pz = 0;
      for (int q = 0; q < 8; ++q) {
        const auto i = static_cast<std::size_t>(m.hex[8 * c2 + q]);
        px += 0.125 * (m.x[i] + u[3 * i]);
        py += 0.125 * (m.y[i] + u[3 * i + 1]);
        pz += 0.125 * (m.z[i] + u[3 * i + 2]);
      }
      const double dx = px - xc, dy = py - m.contact_y;
      switch (m.part[c2]) {
        case 1: vm[c2] = 20e6 + 450e6 * bump(dx, dy, pz - (m.rail_top_z + 0.003), 0.012, 0.02); break;
        case 2: vm[c2] = 1e6; break;
        default: {
          const double depth = m.rail_top_z - pz;
          vm[c2] = 20e6 + 500e6 * bump(dx, dy, pz - (m.rail_top_z - 0.003), 0.012, 0.02) + 30e6 * depth / 0.176;
          if (m.part[c2] == 3 && xc > 0.05) {
            vm[c2] += 150e6 * std::exp(-depth / 0.004);
            peeq[c2] = 2e-3 * std::exp(-depth / 0.003);
          }
        }
      }
    }
    const std::vector<double> velocity(3 * n, 0.0);
    const output::VtuArray points_all[] = {
        {kDisplacementArray, 3, u, {}}, {kVelocityArray, 3, velocity, {}}, {kContactPressureArray, 1, p, {}}};
    const std::vector<std::int32_t> material(m.part.begin(), m.part.end());
    const output::VtuArray cells[] = {{kVonMisesArray, 1, vm, {}},
                                      {kPlasticStrainArray, 1, peeq, {}},
                                      {kPartArray, 1, {}, m.part},
                                      {kMaterialArray, 1, {}, material}};
    char name[64];
    std::snprintf(name, sizeof name, "fields/step_%04d.vtu", k);
    output::write_vtu((dir / name).string(), {m.x, m.y, m.z, m.hex}, points_all, cells);
    char entry[160];
    std::snprintf(entry, sizeof entry, "<DataSet timestep=\"%.9g\" part=\"0\" file=\"%s\"/>\n", t, name);
    pvd << entry;
  }
  pvd << "</Collection>\n</VTKFile>\n";
}

}  // namespace rw::test
