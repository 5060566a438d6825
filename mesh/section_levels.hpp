// Sweep levels over a section mesh (sweep_levels.hpp): which level of the sweep each
// section node carries. A swept quad whose nodes all carry one level is a column of
// plain hexahedra; a quad whose nodes carry two consecutive levels is a transition,
// valid when its finer nodes are one corner or one edge (swept_part.hpp builds the
// 3-to-1 templates for both). Internal to rw_mesh.
#pragma once

#include "mesh/grading.hpp"
#include "mesh/params.hpp"
#include "mesh/section_mesh.hpp"
#include "mesh/sweep_levels.hpp"

#include <array>
#include <functional>
#include <vector>

namespace rw::mesh {

struct QuadLevels {
  enum class Kind { Regular, Edge, Corner } kind;
  int level;  // the coarser level of the quad's nodes (the only one when Regular)
  // Edge: corners k, k+1 (mod 4) are coarse, k+2, k+3 fine. Corner: corner k is fine.
  int k;
};

// Classifies quad q; throws MeshError (internal) for a pattern that is not valid.
QuadLevels classify_quad(const std::array<int, 4>& quad, const std::vector<int>& node_level);

// Estimated shape of the 3-to-1 templates (swept_part.hpp), used to size the
// running-surface layer; the level assignment measures the real ones. With inner
// nodes at kInnerFraction of each rung from its coarse node, measured on a square quad of side a swept over
// fine cells h (a <= 1.5 h): the smallest element's V / A_max (the explicit step
// length) is ~kEdgeThinness a for the edge template and ~kCornerThinness a for the
// corner template, the smallest scaled Jacobian >= 0.51 (edge) and 0.45 (corner)
// for a >= h, falling to 0.43 / 0.35 at a = 0.5 h.
inline constexpr double kInnerFraction = 0.6;
// Smallest rung fraction of the inner nodes (rung_fraction, transition_templates.hpp).
inline constexpr double kMinInnerFraction = 0.1;
inline constexpr double kMaxInnerFraction = 0.8;
inline constexpr double kEdgeThinness = 0.4;
inline constexpr double kCornerThinness = 0.33;
// Shortest rung, relative to the finer level's sweep size, of a transition quad.
inline constexpr double kMinRungRatio = 0.5;
// The parts ask for templates no thinner than this fraction of the contact size
// (the level-0 hexahedra near the running surfaces are about half the contact size
// thin at the head sides and the flange).
inline constexpr double kTemplateLengthFraction = 0.55;

// The running-surface layer of the rail head and the wheel rim: contact-size rows
// down to mesh.fine_depth_m, graded rows down to mesh.path_depth_m (sweep level 0),
// then the transition row, tall enough for the 3-to-1 templates (kMinRungRatio x
// the level-0 sweep size, the path size, and min_length / kEdgeThinness).
SurfaceLayer surface_layer_for(const MeshControls& m);

struct LevelRules {
  // Level wanted for each quad; `exact` quads must keep it at all their nodes, the
  // others' levels are preferences (they bound the sweep aspect ratio).
  std::vector<int> quad_level;
  std::vector<char> exact;
  std::vector<std::vector<int>> same_level;  // node groups that end at one level
  // The sweep and its placement (as SweepInput): the transition templates are
  // measured where they will be built.
  const SweepLevels* levels = nullptr;
  std::function<std::array<double, 3>(const Vec2& p, double s)> place;
  bool reversed = false;
  double min_length = 0;  // smallest V / A_max the templates may have [m]
};

// Smallest scaled Jacobian asked of a transition template (or that of the plain
// fine hexahedra of its quad when those are worse).
inline constexpr double kMinTemplateJacobian = 0.32;

// Node levels: each node takes the finest level of its quads. Invalid quads (levels
// more than one apart, finer nodes neither one corner nor one edge) are first
// repaired by moving preference-only nodes to the coarser level (so that a few small
// quads do not spread a fine level over the section), then by moving nodes to the
// finer level. Then each transition quad's template elements are built where they
// will be (rules.place, every distinct merged cell of its level) and compared with
// the quad's plain fine hexahedra: a V / A_max below min_length and below half the
// plain ones', or a scaled Jacobian below kMinTemplateJacobian and the plain ones'
// with a rung shorter than the fine sweep cells (not when the cells are the short
// ones, near the axle), gives the quad the finer level: the transition moves to
// other quads.
std::vector<int> section_node_levels(const SectionMesh& section, const LevelRules& rules);

}  // namespace rw::mesh
