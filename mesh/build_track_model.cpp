#include "mesh/build_track_model.hpp"

#include "mesh/fasteners.hpp"
#include "mesh/mesh_error.hpp"
#include "mesh/placement.hpp"
#include "mesh/quality.hpp"
#include "mesh/rail_part.hpp"
#include "mesh/slab_part.hpp"
#include "mesh/surfaces.hpp"
#include "mesh/wheel_part.hpp"

#include <algorithm>
#include <cmath>

namespace rw::mesh {
namespace {

struct Joined {
  TrackModelMesh mesh;
  std::vector<std::vector<Index>> node_map;     // [part][local node] -> global
  std::vector<std::vector<Index>> element_map;  // [part][local element] -> global
};

Joined join_parts(const std::vector<const PartMesh*>& parts) {
  Joined j;
  TrackModelMesh& m = j.mesh;
  // Nodes: part after part, each in its own (sweep-local) order.
  for (const PartMesh* pm : parts) {
    std::vector<Index> map(pm->x.size());
    for (std::size_t k = 0; k < map.size(); ++k) {
      map[k] = static_cast<Index>(m.x.size());
      m.x.push_back(pm->x[k]);
      m.y.push_back(pm->y[k]);
      m.z.push_back(pm->z[k]);
    }
    j.node_map.push_back(std::move(map));
  }
  // Elements: material after material, each in the parts' own order.
  j.element_map.resize(parts.size());
  for (std::size_t p = 0; p < parts.size(); ++p) j.element_map[p].assign(parts[p]->part.size(), -1);
  for (Index mat = 0; mat < static_cast<Index>(m.material_names.size()); ++mat) {
    const Index begin = static_cast<Index>(m.part.size());
    for (std::size_t p = 0; p < parts.size(); ++p) {
      const PartMesh& pm = *parts[p];
      for (std::size_t e = 0; e < pm.material.size(); ++e) {
        if (pm.material[e] != mat) continue;
        j.element_map[p][e] = static_cast<Index>(m.part.size());
        for (int c = 0; c < 8; ++c) m.hex.push_back(j.node_map[p][pm.hex[8 * e + c]]);
        m.part.push_back(pm.part[e]);
        m.material.push_back(mat);
      }
    }
    if (static_cast<Index>(m.part.size()) > begin) m.blocks.push_back({mat, begin, static_cast<Index>(m.part.size())});
  }
  // Named faces (outward) and node sets.
  for (std::size_t p = 0; p < parts.size(); ++p) {
    for (const auto& [name, faces] : parts[p]->faces) {
      Surface& s = m.surfaces[name];
      for (const NamedFace& f : faces) {
        const Index e = j.element_map[p][f.element];
        std::array<Index, 4> n;
        for (int c = 0; c < 4; ++c) n[c] = j.node_map[p][f.nodes[c]];
        s.quads.push_back(outward_face(m.hex, e, n));
        s.quad_element.push_back(e);
      }
      triangulate(s);
      m.node_sets[name] = surface_nodes(s);
    }
    for (const auto& [name, nodes] : parts[p]->node_sets) {
      std::vector<Index>& out = m.node_sets[name];
      for (Index n : nodes) out.push_back(j.node_map[p][n]);
      std::sort(out.begin(), out.end());
      out.erase(std::unique(out.begin(), out.end()), out.end());
    }
  }
  for (Index prt = 0; prt < static_cast<Index>(m.part_names.size()); ++prt) {
    std::vector<Index>& set = m.element_sets[m.part_names[prt]];
    for (std::size_t e = 0; e < m.part.size(); ++e) if (m.part[e] == prt) set.push_back(static_cast<Index>(e));
    m.surfaces["boundary_" + m.part_names[prt]] = boundary_surface(m.hex, set);
  }
  return j;
}

double max_edge(const TrackModelMesh& m, const std::array<Index, 4>& q) {
  double h = 0;
  for (int c = 0; c < 4; ++c) {
    const Index a = q[c], b = q[(c + 1) % 4];
    h = std::max(h, std::hypot(m.x[a] - m.x[b], m.y[a] - m.y[b], m.z[a] - m.z[b]));
  }
  return h;
}

}  // namespace

TrackModelMesh build_track_model_mesh(const TrackModelParams& p) {
  validate(p);
  const RailSection section = build_rail_section(rail_drawing(p.rail.profile), p.rail.measured_crown);
  const double cant = p.rail.inclination_denominator > 0 ? std::atan(1.0 / p.rail.inclination_denominator) : 0.0;
  const WheelParams& w = p.wheel;
  const double a_back = w.rolling_circle_from_back_m, a_front = a_back - w.rim_width_m;
  const TreadProfile tread = w.profile == "measured"
                                 ? TreadProfile::from_points(w.measured_tread, a_front, a_back)
                                 : TreadProfile::from_table(wheel_profile_table(w.profile), a_front, a_back);
  const WeldShape weld(p.weld);
  const PlacementResult pl = place_wheel(section, cant, tread, w.rolling_radius_m, weld(p.run.start_x_m));

  const RailPart rail = build_rail_part(p, section, cant, pl.contact_v, pl.rolling_v, weld);
  const std::array<double, 3> centre{p.run.start_x_m, pl.rolling_plane_y, pl.centre_z};
  const WheelPart wheel = build_wheel_part(p, tread, centre, pl.contact_a);
  const SlabPart slab = build_slab_part(p, section.foot_width);
  std::vector<Fastener> fasteners = build_fasteners(p, rail, slab);

  Joined j = join_parts({&rail.mesh, &wheel.mesh, &slab.mesh});
  TrackModelMesh& m = j.mesh;
  m.rail_cant_rad = cant;
  for (Fastener& f : fasteners) {
    for (PadSpring& s : f.springs) {
      s.rail_node = j.node_map[0][s.rail_node];
      s.slab_node = j.node_map[2][s.slab_node];
    }
  }
  m.fasteners = std::move(fasteners);

  WheelPlacement& wp = m.wheel;
  wp.centre = centre;
  wp.rolling_radius = w.rolling_radius_m;
  wp.rolling_plane_y = pl.rolling_plane_y;
  wp.contact_point = {p.run.start_x_m, pl.contact_y, pl.contact_z};
  wp.contact_rail_v = pl.contact_v;
  wp.fine_arc_begin = wheel.fine_arc_begin;
  wp.fine_arc_end = wheel.fine_arc_end;
  wp.path_arc_begin = wheel.path_arc_begin;
  wp.path_arc_end = wheel.path_arc_end;
  wp.slope_matched = pl.slope_matched;
  wp.circumferential_cells = wheel.circumferential_cells;
  wp.transition_rows = wheel.transition_levels;

  check_element_quality(m);
  MeshQuality& q = m.quality;
  const std::vector<double>& layers = rail.levels.level[0].s;
  for (std::size_t k = 1; k + 1 < layers.size(); ++k) {
    const double a = layers[k] - layers[k - 1], b = layers[k + 1] - layers[k];
    q.max_neighbour_ratio_x = std::max(q.max_neighbour_ratio_x, std::max(a / b, b / a));
  }
  const double bw = p.mesh.fine_band_half_width_m;
  // Largest edge of the running-surface quads whose centre lies in the fine zone and
  // band shrunk by half an element (those at the zone edges grade outward).
  const double hf = p.mesh.contact_size_m;
  const double band = std::max(bw - 0.5 * hf, 0.5 * hf);
  auto centre_of = [&](const std::array<Index, 4>& quad) {
    std::array<double, 3> c{0, 0, 0};
    for (Index n : quad) {
      c[0] += m.x[n] / 4;
      c[1] += m.y[n] / 4;
      c[2] += m.z[n] / 4;
    }
    return c;
  };
  for (const auto& quad : m.surfaces.at("rail_top").quads) {
    const auto c = centre_of(quad);
    const double v = c[1] * std::cos(cant) - c[2] * std::sin(cant);
    if (c[0] > p.mesh.fine_zone_start_m + hf && c[0] < p.mesh.fine_zone_end_m - hf && std::abs(v - pl.contact_v) < band) {
      q.rail_fine_size_m = std::max(q.rail_fine_size_m, max_edge(m, quad));
    }
  }
  for (const auto& quad : m.surfaces.at("wheel_tread").quads) {
    const auto c = centre_of(quad);
    double psi = std::atan2(c[0] - centre[0], centre[2] - c[2]);
    while (psi < wheel.fine_arc_begin) psi += 2 * M_PI;
    while (psi > wheel.fine_arc_begin + 2 * M_PI) psi -= 2 * M_PI;
    const double arc = (psi - wheel.fine_arc_begin) * w.rolling_radius_m;
    if (arc > hf && arc < (wheel.fine_arc_end - wheel.fine_arc_begin) * w.rolling_radius_m - hf &&
        std::abs(c[1] - pl.contact_y) < band) {
      q.wheel_fine_size_m = std::max(q.wheel_fine_size_m, max_edge(m, quad));
    }
  }
  return m;
}

}  // namespace rw::mesh
