// Levels of a swept mesh along its sweep coordinate s (x along the rail, arc length
// at the rolling radius around the wheel) [m]. Level 0 holds the node positions of
// the finest sweep; level l + 1 keeps a subset of the nodes of level l: runs of three
// consecutive cells of level l are merged into one cell where the merged cell stays
// within the level's size limit, the other cells are kept as they are. A 3-to-1
// transition element (swept_part.hpp) joins one merged cell to the three cells it
// replaces. Internal to rw_mesh.
#pragma once

#include <vector>

namespace rw::mesh {

struct SweepLevel {
  // Node positions, increasing; cells() = s.size() - 1. Periodic sweeps repeat the
  // first node at the end (s.back() = s.front() + period): node cells() is node 0.
  std::vector<double> s;
  std::vector<int> fine_index;  // level > 0: index of each node in the level before
  std::vector<char> merged;     // level > 0: per cell, 1 if it spans three cells of the level before
  int cells() const { return static_cast<int>(s.size()) - 1; }
};

struct SweepLevels {
  bool periodic = false;
  std::vector<SweepLevel> level;  // level[0] is the finest
  // Nominal cell size of each level along the rolling path [m] (path size times 3^l).
  std::vector<double> nominal;
  // Level l > 0: geometric mean of the smallest and largest cell of level l - 1 inside
  // the merged cells of level l [m] (a triple may join cells of different sizes); the
  // templates' inner nodes are placed for it. Entry 0 unused.
  std::vector<double> merged_fine_size;
  int count() const { return static_cast<int>(level.size()); }
  // Nodes of a level: cells (periodic) or cells + 1 (open).
  int nodes(int l) const { return level[l].cells() + (periodic ? 0 : 1); }
};

// Largest ratio of a level's sweep size to the size (square root of the area) of the
// section quads that carry it: bounds the aspect ratio of the swept hexahedra.
inline constexpr double kMaxSweepAspect = 5.0;

// The coarsest level whose nominal size times `scale` (the wheel: radius / rolling
// radius) is at most kMaxSweepAspect x section_size; 0 if none is.
int coarsest_level_for(const SweepLevels& levels, double section_size, double scale);

// Builds the levels from the level-0 positions s0 (both ends included; periodic:
// s0.back() = s0.front() + period). limits[l - 1] is the largest merged cell of
// level l; a level that would merge nothing ends the list. Nodes at the `keep`
// positions (matched within 1e-12 m) stay nodes of every level: no merged cell
// straddles them. nominal_size: the level-0 cell size along the path.
SweepLevels build_sweep_levels(std::vector<double> s0, bool periodic, double nominal_size,
                               const std::vector<double>& limits, const std::vector<double>& keep);

}  // namespace rw::mesh
