#include "cases/pictures/picture_scene.hpp"

#include "cases/config/schema.hpp"
#include "cases/pictures/hex_fields.hpp"
#include "cases/pictures/run_layout.hpp"
#include "mesh/surfaces.hpp"
#include "render/camera.hpp"
#include "render/contour_frame.hpp"
#include "render/section_cut.hpp"
#include "render/surface_edges.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

namespace rw::pictures {

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

const VtuDataArray& require_array(const VtuDataArray* a, const char* kind, const char* name, std::size_t count,
                                  int components) {
  if (!a) throw VtuError(std::string("field file has no ") + kind + " array \"" + name + "\"");
  if (a->components != components || a->values.size() != count * static_cast<std::size_t>(components))
    throw VtuError(std::string(kind) + " array \"" + name + "\" has " + std::to_string(a->components) +
                   " components (expected " + std::to_string(components) + ")");
  return *a;
}

RunMesh::Selection make_selection(const RunMesh& m, std::span<const int> parts) {
  RunMesh::Selection s;
  s.cells = select_cells(m.part, parts);
  s.nodes = nodes_of_cells(m.hex, m.x.size(), s.cells);
  std::vector<mesh::Index> elements;
  for (std::size_t e = 0; e < s.cells.size(); ++e)
    if (s.cells[e]) {
      elements.push_back(static_cast<mesh::Index>(e));
      for (int c = 0; c < 8; ++c) s.hex.push_back(static_cast<std::uint32_t>(m.hex[8 * e + c]));
    }
  const mesh::Surface surf = mesh::boundary_surface(m.hex, elements);
  std::vector<std::uint32_t> quads;
  quads.reserve(4 * surf.quads.size());
  for (const auto& q : surf.quads)
    for (mesh::Index n : q) quads.push_back(static_cast<std::uint32_t>(n));
  s.triangles = quads_to_triangles(quads);
  s.surface_nodes.assign(m.x.size(), 0);
  for (std::uint32_t n : quads) s.surface_nodes[n] = 1;
  s.mesh_edges = unique_edges(quads, 4);
  s.feature_edges = feature_edges(std::span<const double>(m.xyz), s.triangles, 30.0);
  return s;
}

// The field output's drawn point for node i.
Vec3 drawn_point(const FrameFields& f, std::size_t i) { return {f.cx[i], f.cy[i], f.cz[i]}; }

// Contact point: pressure-weighted centre of the nodes in contact; without
// any, the highest rail surface node within a quarter wheel radius of the
// wheel's x (the wheel's centroid), i.e. the rail top under the wheel.
void find_contact(const RunMesh& m, const VtuMesh& file, FrameFields& f) {
  const std::size_t n = m.x.size();
  if (const VtuDataArray* p = file.point_array(kContactPressureArray)) {
    require_array(p, "point", kContactPressureArray, n, 1);
    Vec3 sum;
    double w = 0;
    for (std::size_t i = 0; i < n; ++i) {
      const double pi = p->values[i];
      if (!(pi > 0) || !m.wheel_nodes[i]) continue;  // the wheel side: one patch, not both faces of it
      sum = sum + pi * drawn_point(f, i);
      w += pi;
    }
    if (w > 0) {
      f.contact = sum / w;
      f.contact_from_pressure = true;
      return;
    }
  }
  double wx = 0;
  std::size_t wn = 0;
  for (std::size_t i = 0; i < n; ++i)
    if (m.wheel_nodes[i]) {
      wx += f.cx[i];
      ++wn;
    }
  const double reach = m.wheel_radius_m > 0 ? 0.25 * m.wheel_radius_m : INFINITY;
  if (wn) wx /= static_cast<double>(wn);
  std::optional<std::size_t> top;
  for (std::size_t i = 0; i < n; ++i) {
    if (!m.rail.nodes[i] || (wn && std::fabs(f.cx[i] - wx) > reach)) continue;
    if (!top || f.cz[i] > f.cz[*top]) top = i;
  }
  if (!top)
    for (std::size_t i = 0; i < n; ++i)
      if (m.drawn.nodes[i] && (!top || f.cz[i] > f.cz[*top])) top = i;
  f.contact = top ? drawn_point(f, *top) : Vec3{};
}

Box3 overview_box(const RunMesh& m, const FrameFields& f) {
  Box3 wheel, all;
  for (std::size_t i = 0; i < m.x.size(); ++i) {
    if (!m.drawn.nodes[i]) continue;
    all.add(drawn_point(f, i));
    if (m.wheel_nodes[i]) wheel.add(drawn_point(f, i));
  }
  if (wheel.empty()) return all;
  // The wheel and the track within 1.25 wheel radii of it (the rail runs on out of the picture).
  const double cx = wheel.center().x, reach = 1.25 * m.wheel_radius_m;
  Box3 box = wheel;
  for (std::size_t i = 0; i < m.x.size(); ++i)
    if (m.drawn.nodes[i] && std::fabs(f.cx[i] - cx) <= reach) box.add(drawn_point(f, i));
  return box;
}

Camera custom_camera(const Vec3& focus, const CustomCamera& c) {
  const double az = c.azimuth_deg * kDeg, el = c.elevation_deg * kDeg;
  Camera cam;
  cam.target = focus;
  cam.eye = focus + c.distance_m * Vec3{std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el)};
  cam.up = {0, 0, 1};
  cam.fov_y_deg = c.fov_deg;
  return cam;
}

std::string number_text(double v, int decimals) {
  char buf[48];
  if (std::fabs(v) < 0.5 * std::pow(10.0, -decimals)) v = 0;  // no "-0.0"
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  return buf;
}

}  // namespace

const std::vector<FieldSpec>& field_specs() {
  static const std::vector<FieldSpec> specs{
      {PictureField::kVonMises, "von_mises", "von Mises stress", "MPa", 1e-6, 1e6},
      {PictureField::kPlasticStrain, "plastic_strain", "Equivalent plastic strain", "%", 100.0, 1e-5},
      {PictureField::kContactPressure, "contact_pressure", "Contact pressure", "MPa", 1e-6, 1e6},
      {PictureField::kDisplacement, "displacement", "Displacement", "mm", 1e3, 1e-6},
  };
  return specs;
}

const FieldSpec& field_spec(PictureField f) {
  for (const FieldSpec& s : field_specs())
    if (s.kind == f) return s;
  return field_specs().front();
}

const char* view_name(View v) {
  switch (v) {
    case View::kOverview: return "overview";
    case View::kContact: return "contact";
    case View::kSection: return "section";
    case View::kWeld: return "weld";
    case View::kCustom: return "custom";
  }
  return "?";
}

const std::vector<View>& all_views() {
  static const std::vector<View> v{View::kOverview, View::kContact, View::kSection, View::kWeld, View::kCustom};
  return v;
}

RunMesh::RunMesh(const VtuMesh& file, bool show_slab) : x(file.x), y(file.y), z(file.z), hex(file.hex) {
  const std::size_t n = x.size(), e = hex.size() / 8;
  part = require_array(file.cell_array(kPartArray), "cell", kPartArray, e, 1).values;
  xyz.resize(3 * n);
  for (std::size_t i = 0; i < n; ++i) {
    xyz[3 * i] = x[i];
    xyz[3 * i + 1] = y[i];
    xyz[3 * i + 2] = z[i];
  }
  volumes = cell_volumes(x, y, z, hex);
  std::vector<int> parts{kPartRail, kPartWeld, kPartWheel};
  if (show_slab) parts.push_back(kPartSlab);
  drawn = make_selection(*this, parts);
  const int rail_parts[] = {kPartRail, kPartWeld};
  rail = make_selection(*this, rail_parts);
  const int wheel_part[] = {kPartWheel};
  wheel_nodes = nodes_of_cells(hex, n, select_cells(part, wheel_part));
  double lo = INFINITY, hi = -INFINITY;
  for (std::size_t i = 0; i < n; ++i)
    if (wheel_nodes[i]) {
      lo = std::min(lo, z[i]);
      hi = std::max(hi, z[i]);
    }
  wheel_radius_m = hi > lo ? 0.5 * (hi - lo) : 0.0;
}

bool RunMesh::matches(const VtuMesh& file) const {
  return file.x == x && file.y == y && file.z == z && file.hex == hex;
}

FrameFields prepare_frame(const RunMesh& m, const VtuMesh& file, PictureField field, double scale) {
  const std::size_t n = m.x.size(), e = m.hex.size() / 8;
  const VtuDataArray& u = require_array(file.point_array(kDisplacementArray), "point", kDisplacementArray, n, 3);
  FrameFields f;
  DisplacementSplit split = split_displacement(m.x, m.y, m.z, u.values, m.wheel_nodes, scale);
  f.drawn_u = std::move(split.drawn);
  f.cx.resize(n);
  f.cy.resize(n);
  f.cz.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    f.cx[i] = m.x[i] + f.drawn_u[3 * i];
    f.cy[i] = m.y[i] + f.drawn_u[3 * i + 1];
    f.cz[i] = m.z[i] + f.drawn_u[3 * i + 2];
  }
  // Averaged over the drawn cells (rail, weld metal, wheel, maybe slab); the
  // rail selection is a subset, so the weld view sees the same nodal values.
  switch (field) {
    case PictureField::kVonMises:
    case PictureField::kPlasticStrain: {
      const char* name = field == PictureField::kVonMises ? kVonMisesArray : kPlasticStrainArray;
      const VtuDataArray& a = require_array(file.cell_array(name), "cell", name, e, 1);
      f.scalar = nodal_average(m.hex, n, a.values, m.volumes, m.drawn.cells);
      break;
    }
    case PictureField::kContactPressure:
      f.scalar = require_array(file.point_array(kContactPressureArray), "point", kContactPressureArray, n, 1).values;
      break;
    case PictureField::kDisplacement: f.scalar = vector_magnitude(split.deformation); break;
  }
  find_contact(m, file, f);
  return f;
}

double selection_max(const RunMesh::Selection& s, const FrameFields& f) {
  double mx = 0;
  for (std::size_t i = 0; i < s.nodes.size(); ++i)
    if (s.nodes[i]) mx = std::max(mx, f.scalar[i]);
  return mx;
}

ColorMap picture_color_map(int bands, double max) { return make_color_map("fe_classic", bands, 0.0, max); }

Image render_picture(SurfaceRenderer& renderer, Font& font, const RunMesh& m, const FrameFields& f,
                     const PictureSpec& spec) {
  const FieldSpec& fs = field_spec(spec.field);
  const bool weld_view = spec.view == View::kWeld;
  const RunMesh::Selection& sel = weld_view ? m.rail : m.drawn;
  const double aspect = static_cast<double>(spec.width) / spec.height;
  const double radius = weld_view ? 1.5 * spec.closeup_radius_m : spec.closeup_radius_m;
  Vec3 focus = f.contact;
  if (weld_view) {  // the rail top over the weld centre, on the contact line
    double top = -INFINITY;
    for (std::size_t i = 0; i < m.x.size(); ++i)
      if (sel.nodes[i] && std::fabs(f.cx[i]) <= 0.5 * radius) top = std::max(top, f.cz[i]);
    focus = {0.0, f.contact.y, std::isfinite(top) ? top : f.contact.z};
  }

  ContourFrame frame;
  frame.width = spec.width;
  frame.height = spec.height;
  SceneLayer surface;
  surface.mesh.positions = std::span<const double>(m.xyz);
  surface.mesh.triangles = sel.triangles;
  surface.mesh.scalar = std::span<const double>(f.scalar);
  surface.mesh.displacement = std::span<const double>(f.drawn_u);
  surface.mesh.displacement_scale = 1.0;
  surface.mesh.edges = spec.view == View::kOverview ? sel.feature_edges : sel.mesh_edges;

  // Section and weld views: cut the drawn cells at y = y_contact and clip the surfaces there.
  const bool cut_open = spec.view == View::kSection || weld_view;
  const Plane plane{{0, 1, 0}, focus.y};
  SectionCut cut;
  if (cut_open) {
    cut = cut_hex_mesh(HexMeshView{std::span<const double>(f.cx), std::span<const double>(f.cy),
                                   std::span<const double>(f.cz), sel.hex, HexLayout::element_major,
                                   std::span<const double>(f.scalar)},
                       plane);
    frame.scene.clip = plane;
    surface.style.clipped = true;
  }
  frame.scene.layers.push_back(surface);
  if (cut_open && !cut.triangles.empty()) frame.scene.layers.push_back({cut.surface(), {}});

  // The legend's Max/Min: the values drawn — surface nodes (on the kept side
  // of a cut) and cut vertices, within the view's sphere for the close views.
  double lo = INFINITY, hi = -INFINITY;
  const bool local = spec.view != View::kOverview && spec.view != View::kCustom;
  const auto shown = [&](const Vec3& p, double v) {
    if (local && length(p - focus) > radius) return;
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  };
  for (std::size_t i = 0; i < m.x.size(); ++i)
    if (sel.surface_nodes[i] && (!cut_open || f.cy[i] <= plane.offset)) shown(drawn_point(f, i), f.scalar[i]);
  for (std::size_t v = 0; v < cut.vertex_count(); ++v)
    shown({cut.positions[3 * v], cut.positions[3 * v + 1], cut.positions[3 * v + 2]}, cut.scalar[v]);
  if (!std::isfinite(lo)) lo = hi = 0;
  const double top = std::max(spec.scale_max.value_or(hi), fs.min_scale_max);
  frame.scene.color_map = picture_color_map(spec.bands, top);
  frame.legend = LegendSpec{fs.legend_title, fs.unit, fs.display_scale, lo, hi};

  CameraPresetInput in;
  in.focus = focus;
  in.radius = radius;
  in.section_normal = plane.normal;
  in.aspect = aspect;
  switch (spec.view) {
    case View::kOverview:
      in.model = overview_box(m, f);
      frame.camera = camera_preset("overview", in);
      break;
    case View::kContact: frame.camera = camera_preset("contact", in); break;
    case View::kSection: frame.camera = camera_preset("section", in); break;
    case View::kWeld: {
      // The preset looks from the field side (-y); mirror it to see the cut face (+y side).
      frame.camera = camera_preset("weld", in);
      frame.camera.eye.y = 2 * focus.y - frame.camera.eye.y;
      break;
    }
    case View::kCustom: frame.camera = custom_camera(focus, spec.custom); break;
  }

  frame.title = spec.title;
  std::string sub = std::string(fs.legend_title) + ", " + view_name(spec.view) + " view";
  if (cut_open) sub += ", cut y = " + number_text(focus.y * 1e3, 1) + " mm";
  if (spec.deformation_scale != 1.0) sub += ", deformation x " + shortest_number(spec.deformation_scale);
  frame.title.subtitle = frame.title.subtitle.empty() ? sub : frame.title.subtitle + ", " + sub;
  return render_contour_frame(renderer, font, frame);
}

}  // namespace rw::pictures
