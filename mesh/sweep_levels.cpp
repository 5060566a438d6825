#include "mesh/sweep_levels.hpp"

#include "mesh/grading.hpp"
#include "mesh/mesh_error.hpp"

#include <algorithm>
#include <cmath>

namespace rw::mesh {
namespace {

// Next level: triples of mergeable cells (grading.hpp triple_starts) become one cell.
SweepLevel coarsen(const SweepLevel& fine, bool periodic, double limit, const std::vector<char>& locked) {
  const int n = fine.cells();
  std::vector<double> size(n);
  for (int c = 0; c < n; ++c) size[c] = fine.s[c + 1] - fine.s[c];
  const std::vector<char> start = triple_starts(size, limit, locked, periodic);
  // Kept nodes: every node but the two inner nodes of each triple.
  std::vector<char> inner(n, 0);
  for (int c = 0; c < n; ++c) {
    if (!start[c]) continue;
    inner[(c + 1) % n] = inner[(c + 2) % n] = 1;
  }
  SweepLevel out;
  for (int t = 0; t < n; ++t) {
    if (inner[t]) continue;
    out.s.push_back(fine.s[t]);
    out.fine_index.push_back(t);
  }
  // Closing node: the period's repeat of node 0, or the open sweep's last node.
  if (periodic) {
    out.s.push_back(out.s.front() + (fine.s.back() - fine.s.front()));
  } else {
    out.s.push_back(fine.s.back());
    out.fine_index.push_back(n);
  }
  const int m = out.cells();
  out.merged.resize(m);
  for (int k = 0; k < m; ++k) {
    const int next = k + 1 < static_cast<int>(out.fine_index.size()) ? out.fine_index[k + 1] : out.fine_index[0] + n;
    const int span = next - out.fine_index[k];
    if (span != 1 && span != 3) throw MeshError("internal: sweep level merged " + std::to_string(span) + " cells");
    out.merged[k] = span == 3;
  }
  return out;
}

}  // namespace

int coarsest_level_for(const SweepLevels& levels, double section_size, double scale) {
  int l = 0;
  while (l + 1 < levels.count() && levels.nominal[l + 1] * scale <= kMaxSweepAspect * section_size) ++l;
  return l;
}

SweepLevels build_sweep_levels(std::vector<double> s0, bool periodic, double nominal_size,
                               const std::vector<double>& limits, const std::vector<double>& keep) {
  SweepLevels out;
  out.periodic = periodic;
  out.level.push_back({std::move(s0), {}, {}});
  out.nominal.push_back(nominal_size);
  out.merged_fine_size.push_back(0);
  for (double limit : limits) {
    const SweepLevel& fine = out.level.back();
    std::vector<char> locked(fine.s.size(), 0);
    for (double k : keep) {
      for (std::size_t t = 0; t < fine.s.size(); ++t) if (std::abs(fine.s[t] - k) <= 1e-12) locked[t] = 1;
    }
    SweepLevel next = coarsen(fine, periodic, limit, locked);
    if (next.cells() == fine.cells() || next.cells() < 3) break;
    double lo = 1e300, hi = 0;
    for (int c = 0; c < next.cells(); ++c) {
      if (!next.merged[c]) continue;
      for (int k = 0; k < 3; ++k) {
        const int t = next.fine_index[c] + k;
        const int w = t % fine.cells();
        const double size = fine.s[w + 1] - fine.s[w];
        lo = std::min(lo, size);
        hi = std::max(hi, size);
      }
    }
    out.level.push_back(std::move(next));
    out.nominal.push_back(out.nominal.back() * 3);
    out.merged_fine_size.push_back(std::sqrt(lo * hi));
  }
  return out;
}

}  // namespace rw::mesh
