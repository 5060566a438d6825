// Contour pictures of a run's field outputs: the run's hex mesh turned into
// drawable surfaces (RunMesh, once per run), one field output turned into
// nodal values and drawn positions (FrameFields), and one picture of it from
// a named view (render_picture). Scalars are nodal: cell fields (von Mises,
// plastic strain) are averaged onto the nodes, volume-weighted, so contours
// are continuous with crisp band borders as in FE post-processors; the
// legend's Max/Min are those drawn values (a coarse mesh lowers the one-point
// peak a little; summary.json keeps the cell maxima).
//
// Views (frame: x along the track, weld at x = 0, y toward the track centre, z up):
//   overview  wheel and the rail around it, 3/4 view from the field side
//   contact   close-up of a sphere of closeup_radius around the contact point
//   section   the longitudinal cut y = y_contact through rail and wheel, seen from
//             +y: the subsurface stress (the cut faces coloured by the field)
//   weld      the weld region (rail and weld metal, cut at y_contact) from above
//             the track-centre side: residual stress after the pass
//   custom    the output.camera_* keys: azimuth/elevation/distance from the contact point
// All inputs are borrowed for the call; RunMesh and FrameFields own their arrays.
#pragma once

#include "cases/config/case_config.hpp"
#include "cases/pictures/vtu_reader.hpp"
#include "render/color_map.hpp"
#include "render/font.hpp"
#include "render/image.hpp"
#include "render/surface_renderer.hpp"
#include "render/title_block.hpp"
#include "render/vec.hpp"

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace rw::pictures {

struct FieldSpec {
  PictureField kind;
  const char* name;          // the output.field / --field value
  const char* legend_title;
  const char* unit;          // displayed unit
  double display_scale;      // displayed = SI value * this
  double min_scale_max;      // the colour scale's top is at least this [SI] (a field that is 0 everywhere)
};
const FieldSpec& field_spec(PictureField f);
const std::vector<FieldSpec>& field_specs();

enum class View { kOverview, kContact, kSection, kWeld, kCustom };
const char* view_name(View v);
const std::vector<View>& all_views();

// The mesh of a run, the same in every field output: reference coordinates,
// cell parts and volumes, and the boundary surfaces of the drawn parts (rail,
// weld, wheel, and the slab when show_slab) and of the rail alone (rail +
// weld, for the weld view). Triangles and edges index the mesh nodes.
struct RunMesh {
  struct Selection {
    std::vector<std::uint8_t> cells, nodes;   // [e], [n] flags
    std::vector<std::uint8_t> surface_nodes;  // [n] flags: nodes of the boundary faces
    std::vector<std::uint32_t> hex;           // [8k] connectivity of the selected cells
    std::vector<std::uint32_t> triangles;     // [3m] boundary faces (two per quad)
    std::vector<std::uint32_t> mesh_edges;    // [2k] element edges on the boundary
    std::vector<std::uint32_t> feature_edges; // [2k] creases > 30 deg and open borders
  };
  std::vector<double> x, y, z;      // [n] reference coordinates
  std::vector<double> xyz;          // [3n] the same, interleaved
  std::vector<std::int32_t> hex;    // [8e]
  std::vector<double> part;         // [e]
  std::vector<double> volumes;      // [e] reference volumes
  std::vector<std::uint8_t> wheel_nodes;  // [n]
  double wheel_radius_m = 0;        // half the wheel's height; 0 without a wheel
  Selection drawn, rail;

  // Throws VtuError when the file has no "part" cell array.
  RunMesh(const VtuMesh& mesh, bool show_slab);
  // True when `mesh` has the same points and cells (so this RunMesh serves it).
  bool matches(const VtuMesh& mesh) const;
};

// One field output prepared for drawing.
struct FrameFields {
  std::vector<double> scalar;    // [n] nodal field, SI
  std::vector<double> drawn_u;   // [3n] displacement to draw (scale applied, rigid wheel motion kept)
  std::vector<double> cx, cy, cz;  // [n] drawn positions
  Vec3 contact;                  // drawn contact point: pressure-weighted patch centre, else the rail top under the wheel
  bool contact_from_pressure = false;
};

// Throws VtuError naming the missing array (displacement; the field's array).
FrameFields prepare_frame(const RunMesh& mesh, const VtuMesh& file, PictureField field, double deformation_scale);

// Largest nodal value over the selection's nodes.
double selection_max(const RunMesh::Selection& s, const FrameFields& f);

struct CustomCamera {
  double azimuth_deg = -70, elevation_deg = 15, distance_m = 0.3, fov_deg = 30;
};

struct PictureSpec {
  View view = View::kOverview;
  PictureField field = PictureField::kVonMises;
  int width = 1600, height = 900;
  int bands = 12;
  std::optional<double> scale_max;  // top of the colour scale [SI]; nullopt: the largest value shown
  double closeup_radius_m = 0.04;
  CustomCamera custom;
  TitleInfo title;                  // the view and field are added to the subtitle
  double deformation_scale = 1;     // for the subtitle
};

// The banded map of the pictures: fe_classic, `bands` bands over [0, max].
ColorMap picture_color_map(int bands, double max);

Image render_picture(SurfaceRenderer& renderer, Font& font, const RunMesh& mesh, const FrameFields& frame,
                     const PictureSpec& spec);

}  // namespace rw::pictures
