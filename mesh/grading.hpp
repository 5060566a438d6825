// One-dimensional graded node distributions (element sizes in metres).
// A SizeField gives the target element size along a line or a circle: inside a
// zone the zone's size; away from the zones the size grows by `ratio` per element
// (h = h_zone + ln(ratio) * distance, so neighbouring cells differ by <= ratio),
// capped at max_size.
#pragma once

#include <string>
#include <vector>

namespace rw::mesh {

struct SizeZone {
  double lo, hi, size;
};

struct SizeField {
  std::vector<SizeZone> zones;
  double max_size = 0;
  double ratio = 1.3;
  double period = 0;  // > 0: positions lie on a circle of this circumference
  double at(double x) const;
};

// Nodes from a to b inclusive, containing the fixed points inside (a, b), taken in
// priority order: a point closer than half the local size to a point already kept
// is dropped. Each interval between kept points gets ceil(integral of dx / h) cells
// placed at equal increments of that integral, so cells never exceed the target.
std::vector<double> graded_nodes(double a, double b, const SizeField& field, std::vector<double> fixed);

// Number of cells graded_nodes puts between a and b without fixed points, and the
// nodes for a prescribed number of cells (same placement rule).
int graded_cell_count(double a, double b, const SizeField& field);
std::vector<double> graded_nodes_count(double a, double b, const SizeField& field, int cells);

// Cell sizes of a column of n cells that sum to length: n_const cells of size
// `first`, then a geometric progression with one ratio in [1, max_ratio] (solved).
// A column too short for that gets n equal cells; one too long is scaled up.
std::vector<double> column_cells(double length, int n, double first, int n_const, double max_ratio);

// Number of cells a column needs so that column_cells keeps its ratio <= ratio
// while cells do not exceed max_size.
int column_cell_count(double length, double first, int n_const, double ratio, double max_size);

// Cells to merge by three: runs of consecutive cells with 3 x size <= limit that do
// not pass a locked node (locked[k]: node k, at the start of cell k) become
// triples; a run's 1 or 2 leftover cells stay single at its ends (the larger end
// first). Returns 1 per cell where a triple starts. Periodic: cell n - 1 is followed
// by cell 0 (a triple may wrap).
std::vector<char> triple_starts(const std::vector<double>& sizes, double limit, const std::vector<char>& locked,
                                bool periodic);

// Rows of a running-surface layer, from the surface down: `fine` down to fine_depth,
// then growing by `ratio` until the layer reaches path_depth (path_rows rows: they
// carry the finest sweep level), then one row of at least min_last (the row that
// carries the 3-to-1 sweep transition).
struct SurfaceLayer {
  std::vector<double> rows;
  int path_rows = 0;
  double ratio = 1, min_last = 0;
  double depth() const;
  // The layer cut to fit a section that leaves `room` [m] under the running surface:
  // path rows are dropped from the bottom (at least one is kept) until
  // depth() + extra_rows x the last row <= room (the last row is resized to
  // max(ratio x the row above, min_last)). Throws MeshError when even one row does
  // not fit; `where` names the section in the message.
  SurfaceLayer fitted(double room, double extra_rows, const std::string& where) const;
};
SurfaceLayer surface_layer(double fine, double fine_depth, double ratio, double path_depth, double min_last);

// Positions (0 = start, length = end) from cell sizes.
std::vector<double> cumulative(const std::vector<double>& cells);

}  // namespace rw::mesh
