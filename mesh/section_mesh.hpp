// SectionMesh: a 2D structured multi-block quad mesh of a cross-section (rail
// section in (v, w), wheel section in (a, r)), built block by block from grids of
// points; nodes shared between blocks are merged when their coordinates are
// bit-identical (callers pass the same points to both blocks). Quads are counter-
// clockwise in the section plane. Boundary edges on the outline carry a tag.
// Nodes closer than 1 nm are merged (landmarks reached along different paths differ
// by rounding only).
#pragma once

#include "mesh/path2d.hpp"

#include <array>
#include <cstdint>
#include <unordered_map>
#include <vector>

namespace rw::mesh {

enum class EdgeTag : std::int8_t {
  None = -1,
  // rail outline
  Crown, HeadSide, Jaw, HeadFillet, Web, FootFillet, FootTop, FootEdge, FootBottom,
  // wheel outline
  Tread, FrontFace, BackFace, RimUnderside, WebFace, HubTop, HubSide, Bore,
};

struct SectionMesh {
  struct TaggedEdge {
    int quad, local;  // local edge k joins quad corners k and (k + 1) % 4
    EdgeTag tag;
  };
  std::vector<Vec2> nodes;
  std::vector<std::array<int, 4>> quads;
  std::vector<int> quad_block;
  // Layered blocks under a running surface: row counted from the surface (0 at the
  // surface) and column along it; -1 elsewhere.
  std::vector<int> quad_depth_row, quad_column;
  // Rows of the fitted running-surface layer above its transition row (the rows at
  // the finest sweep level: SurfaceLayer::path_rows after fitting).
  int layer_path_rows = 0;
  std::vector<TaggedEdge> edges;
};

// Mean of the four corners of quad q, and its area.
Vec2 quad_centroid(const SectionMesh& m, int q);
double quad_area(const SectionMesh& m, int q);

// Points of a block: grid[i][j], i = 0..ni along the bottom edge (left to right),
// j = 0..nj upward.
using Grid = std::vector<std::vector<Vec2>>;

// Layer indices of a grid's quads (SectionMesh::quad_depth_row / quad_column): the
// grid's top row (j = nj - 1) is depth row rows_above; column i is col0 + i (col0 < 0:
// no column index). rows_above < 0: not a layered block.
struct SectionLayering {
  int rows_above = -1, col0 = -1;
};

class SectionBuilder {
 public:
  // Tags of the cell edges on the four sides: bottom and top have ni entries (left
  // to right), left and right nj entries (bottom to top).
  struct SideTags {
    std::vector<EdgeTag> bottom, right, top, left;
  };
  // layering: depth rows and columns of the grid's quads (below).
  void add(const Grid& grid, int block, const SideTags& tags, SectionLayering layering = {});
  // One quad (corners counter-clockwise), edge k from corner k to k + 1 tagged tags[k].
  void add_quad(const std::array<Vec2, 4>& corners, int block, const std::array<EdgeTag, 4>& tags, int depth_row);
  int node(const Vec2& p);
  SectionMesh take() { return std::move(mesh_); }

 private:
  struct Key {
    std::int64_t a, b;
    bool operator==(const Key&) const = default;
  };
  struct KeyHash {
    std::size_t operator()(const Key& k) const {
      return static_cast<std::size_t>(k.a) * 0x9E3779B97F4A7C15ull ^ static_cast<std::size_t>(k.b + (k.a << 6));
    }
  };
  SectionMesh mesh_;
  std::unordered_map<Key, int, KeyHash> ids_;
};

// Quality-guarded Laplacian smoothing: each interior node (not on the section's
// boundary, not frozen) moves to the mean of its edge neighbours only when that
// raises the smallest corner scaled Jacobian of its quads without making any of them
// thinner (area / longest edge); boundary and well-shaped regions stay as they are.
void smooth_section(SectionMesh& m, const std::vector<bool>& frozen, int sweeps);

// A row of 2D 3-to-1 transitions under the polyline `top` (left to right): each
// group of three cells starting at a `merge` index becomes one cell of the row's
// lower line, `height` below `top` (straight down, -y); the others stay single.
// The quads (counter-clockwise) follow the template of swept_part.hpp with inner
// nodes at `inner_fraction` of the height from the lower line.
struct MergeRow {
  std::vector<Vec2> bottom;
  std::vector<std::array<Vec2, 4>> quads;
  std::vector<std::array<bool, 2>> ends;  // per quad: its left / right edge is the row's end
};
MergeRow merge_row(const std::vector<Vec2>& top, const std::vector<char>& merge_start, double height,
                   double inner_fraction);

// Transfinite (Coons) interpolation of a block from its four edges (corners must
// coincide: bottom[0] = left[0], bottom.back() = right[0], top[0] = left.back(),
// top.back() = right.back()).
Grid tfi_block(const std::vector<Vec2>& bottom, const std::vector<Vec2>& top, const std::vector<Vec2>& left,
               const std::vector<Vec2>& right);

// TFI of a quad given its four edges in counter-clockwise order around the block
// (e0: corner 0 -> 1, e1: 1 -> 2, e2: 2 -> 3, e3: 3 -> 0); tags likewise per edge.
Grid tfi_loop(const std::vector<Vec2>& e0, const std::vector<Vec2>& e1, const std::vector<Vec2>& e2,
              const std::vector<Vec2>& e3);
std::vector<EdgeTag> reversed(std::vector<EdgeTag> t);
std::vector<Vec2> reversed(std::vector<Vec2> p);

// Points of a boundary polyline moved inward by `depth`: along the inward normal
// (the material lies to the right of the walking direction), blended toward
// `start_dir` / `end_dir` (unit vectors) over the first / last `blend` fraction of
// the length so that the offset line ends on given neighbouring block edges.
std::vector<Vec2> offset_inward(const std::vector<Vec2>& pts, double depth, const Vec2& start_dir, const Vec2& end_dir,
                                double blend);

// Points along the straight segment a -> b at the given fractions.
std::vector<Vec2> segment_points(const Vec2& a, const Vec2& b, const std::vector<double>& fractions);
std::vector<double> uniform_fractions(int cells);

// Straight columns from bottom[i] to top[i]; column i has nodes at fractions t[i][j]
// (0 at the bottom, 1 at the top, increasing).
Grid column_block(const std::vector<Vec2>& bottom, const std::vector<Vec2>& top,
                  const std::vector<std::vector<double>>& t);

// Points on a path at the given arc lengths / at n uniform cells / at fractions of
// its length; `reversed` walks the path from its end.
std::vector<Vec2> points_at(const Path2D& path, const std::vector<double>& s, bool reversed = false);
std::vector<Vec2> points_uniform(const Path2D& path, int cells, bool reversed = false);
std::vector<Vec2> points_at_fractions(const Path2D& path, const std::vector<double>& f, bool reversed = false);
// Normalised cumulative chord length of a polyline (0 .. 1).
std::vector<double> chord_fractions(const std::vector<Vec2>& pts);
// Joins polylines that share end points (the first point of each later piece is dropped).
std::vector<Vec2> join(std::initializer_list<std::vector<Vec2>> pieces);
Path2D line_path(const Vec2& a, const Vec2& b);

}  // namespace rw::mesh
