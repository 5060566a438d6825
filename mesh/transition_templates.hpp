// The 3-to-1 sweep transition templates (swept_part.hpp) as topology and section
// points, shared by the sweeper (which numbers their nodes) and the level
// assignment (section_levels.hpp, which measures the elements they would make).
// A template spans one merged cell: sweep positions 0..3 are the four fine node
// positions (0 and 3 the merged cell's ends, where the coarse nodes are). Template
// points: 0..3 the quad's corners, 4 + i the inner point on the rung (edge from a
// coarse to a fine corner) starting at coarse corner i, 8 the corner template's
// diagonal point. Internal to rw_mesh.
#pragma once

#include "mesh/path2d.hpp"
#include "mesh/section_levels.hpp"

#include <array>
#include <functional>
#include <utility>
#include <vector>

namespace rw::mesh {

inline constexpr int kDiagonalPoint = 8;

// One template hexahedron: (template point, sweep position 0..3) per corner, in VTK
// order for a right-handed (section first coordinate, second coordinate, s).
using TemplateHex = std::array<std::pair<int, int>, 8>;

// The hexahedra of quad levels ql (Edge: 4, Corner: 5; none for Regular).
std::vector<TemplateHex> template_hexes(const QuadLevels& ql);

// Quad corner at the fine end of the rung starting at coarse corner i.
int rung_fine_corner(const QuadLevels& ql, int i);

// Fraction of a rung's length from its coarse node to its inner point: the inner
// point sits about one fine sweep cell h from the coarse node, so that the template
// quads next to the coarse node have angles near 45 degrees in the (sweep, rung)
// plane, between kMinInnerFraction and kInnerFraction of the rung; up to
// kMaxInnerFraction for cells longer than the rung while the inner point stays
// 1.3 x min_gap from the fine node (the template layer between them is about that
// thin; 1.3 leaves room for its skew, 1.0 refined the coarse preset to 64k elements).
double rung_fraction(double rung_length, double h, double min_gap);

// Global position of section point p at sweep position s (SweepInput::place).
using PlaceFn = std::function<std::array<double, 3>(const Vec2& p, double s)>;

// Length in space of the sweep step 0 -> ds at section point p [m].
double sweep_length(const PlaceFn& place, const Vec2& p, double ds);

// rung_fraction of the rung coarse -> fine for a fine sweep cell of nominal size ds
// (sweep coordinate), measured in space at the rung's midpoint.
double rung_fraction_at(const PlaceFn& place, const Vec2& coarse, const Vec2& fine, double ds, double min_gap);

// Section positions of the template points 0..8 of a transition quad (corners
// `corner`, counter-clockwise) with the rung fractions f[i] (index of the coarse
// corner; unused entries ignored). Points a template does not use are left at 0.
std::array<Vec2, 9> template_points(const std::array<Vec2, 4>& corner, const QuadLevels& ql,
                                    const std::array<double, 4>& f);

}  // namespace rw::mesh
