#include "mesh/grading.hpp"

#include "mesh/mesh_error.hpp"

#include <algorithm>
#include <cmath>
#include <string>

namespace rw::mesh {

double SizeField::at(double x) const {
  double h = max_size;
  // Slightly below ln(ratio): cells between fixed points are rounded up in number,
  // which can raise neighbour ratios a little where intervals meet.
  const double slope = 0.9 * std::log(ratio);
  for (const SizeZone& z : zones) {
    double d = 0;
    if (period > 0) {
      // Distance on the circle from x to the arc [lo, hi] (lo may exceed hi: wraps).
      auto wrap = [&](double v) { return v - period * std::floor(v / period); };
      const double len = wrap(z.hi - z.lo);
      const double t = wrap(x - z.lo);
      d = (z.hi - z.lo >= period) || t <= len ? 0.0 : std::min(t - len, period - t);
    } else {
      d = x < z.lo ? z.lo - x : (x > z.hi ? x - z.hi : 0.0);
    }
    h = std::min(h, z.size + slope * d);
  }
  return h;
}

namespace {

// Cumulative integral of dx / h over equal steps of [x0, x1], fine enough to resolve
// the smallest zone size (>= 20 steps per smallest cell).
std::vector<double> inverse_size_integral(double x0, double x1, const SizeField& field) {
  double hmin = field.max_size;
  for (const SizeZone& z : field.zones) hmin = std::min(hmin, z.size);
  const int n = static_cast<int>(std::clamp(std::ceil(20 * (x1 - x0) / hmin), 512.0, 4e6));
  std::vector<double> cum(n + 1, 0.0);
  for (int i = 0; i < n; ++i) {
    const double xm = x0 + (x1 - x0) * (i + 0.5) / n;
    cum[i + 1] = cum[i] + (x1 - x0) / n / field.at(xm);
  }
  return cum;
}

int cell_count(const std::vector<double>& cum) {
  return std::max(1, static_cast<int>(std::ceil(cum.back() - 1e-6)));
}

// Appends the n - 1 interior nodes and x1: equal increments of the integral.
void place(double x0, double x1, const std::vector<double>& cum, int n, std::vector<double>& nodes) {
  const std::size_t steps = cum.size() - 1;
  for (int c = 1; c < n; ++c) {
    const double target = cum.back() * c / n;
    const auto it = std::lower_bound(cum.begin(), cum.end(), target);
    const std::size_t i = std::clamp<std::size_t>(it - cum.begin(), 1, steps);
    const double w = (target - cum[i - 1]) / (cum[i] - cum[i - 1]);
    nodes.push_back(x0 + (x1 - x0) * (i - 1 + w) / steps);
  }
  nodes.push_back(x1);
}
}  // namespace

std::vector<double> graded_nodes(double a, double b, const SizeField& field, std::vector<double> fixed) {
  // Fixed points in priority order; one closer than half the local size to a kept
  // point is dropped (it would make a sliver cell).
  std::vector<double> breaks{a, b};
  for (double f : fixed) {
    if (f <= a || f >= b) continue;
    bool clear = true;
    for (double k : breaks) clear &= std::abs(f - k) >= 0.5 * field.at(f);
    if (clear) breaks.push_back(f);
  }
  std::sort(breaks.begin(), breaks.end());
  std::vector<double> nodes{breaks.front()};
  for (std::size_t k = 0; k + 1 < breaks.size(); ++k) {
    const std::vector<double> cum = inverse_size_integral(breaks[k], breaks[k + 1], field);
    place(breaks[k], breaks[k + 1], cum, cell_count(cum), nodes);
  }
  return nodes;
}

int graded_cell_count(double a, double b, const SizeField& field) {
  return cell_count(inverse_size_integral(a, b, field));
}

std::vector<double> graded_nodes_count(double a, double b, const SizeField& field, int cells) {
  std::vector<double> nodes{a};
  place(a, b, inverse_size_integral(a, b, field), std::max(1, cells), nodes);
  return nodes;
}

namespace {
double column_sum(int n, double first, int n_const, double q) {
  double s = 0, h = first;
  for (int k = 0; k < n; ++k) {
    if (k >= n_const) h *= q;
    s += h;
  }
  return s;
}
}  // namespace

std::vector<double> column_cells(double length, int n, double first, int n_const, double max_ratio) {
  n_const = std::clamp(n_const, 0, n);
  // Too short for `first` cells without shrinking: uniform cells.
  if (column_sum(n, first, n_const, 1.0) >= length) return std::vector<double>(n, length / n);
  double q = std::max(1.0, max_ratio);
  if (column_sum(n, first, n_const, q) > length) {
    double lo = 1.0, hi = q;
    for (int it = 0; it < 100; ++it) {
      const double mid = 0.5 * (lo + hi);
      if (column_sum(n, first, n_const, mid) < length) lo = mid; else hi = mid;
    }
    q = 0.5 * (lo + hi);
  }
  std::vector<double> cells(n);
  double h = first, s = 0;
  for (int k = 0; k < n; ++k) {
    if (k >= n_const) h *= q;
    cells[k] = h;
    s += h;
  }
  for (double& c : cells) c *= length / s;
  return cells;
}

int column_cell_count(double length, double first, int n_const, double ratio, double max_size) {
  double s = 0, h = first;
  int n = 0;
  while (s < length * (1 - 1e-9)) {
    if (n >= n_const) h = std::min(h * ratio, std::max(max_size, first));
    s += h;
    ++n;
  }
  return std::max(n, 1);
}

std::vector<char> triple_starts(const std::vector<double>& size, double limit, const std::vector<char>& locked,
                                bool periodic) {
  const int n = static_cast<int>(size.size());
  std::vector<char> flag(n), start(n, 0);
  for (int c = 0; c < n; ++c) flag[c] = 3 * size[c] <= limit;
  auto wrap = [&](int t) { return periodic ? ((t % n) + n) % n : t; };
  // Walk start: a locked node, else the start of a run, else cell 0.
  int first = 0;
  if (periodic) {
    int run = -1, lock = -1;
    for (int t = 0; t < n; ++t) {
      if (run < 0 && flag[t] && !flag[wrap(t - 1)]) run = t;
      if (lock < 0 && locked[t]) lock = t;
    }
    first = lock >= 0 ? lock : (run >= 0 ? run : 0);
  }
  for (int off = 0; off < n;) {
    const int c = wrap(first + off);
    if (!flag[c]) {
      ++off;
      continue;
    }
    int len = 1;
    while (off + len < n && flag[wrap(first + off + len)] && !locked[wrap(first + off + len)]) ++len;
    const int r = len % 3;
    const int lead = r == 2 ? 1 : (r == 1 && size[c] >= size[wrap(c + len - 1)] ? 1 : 0);
    for (int k = lead; k + 3 <= len - (r - lead); k += 3) start[wrap(c + k)] = 1;
    off += len;
  }
  return start;
}

double SurfaceLayer::depth() const {
  double d = 0;
  for (double r : rows) d += r;
  return d;
}

SurfaceLayer surface_layer(double fine, double fine_depth, double ratio, double path_depth, double min_last) {
  SurfaceLayer l;
  const int n_fine = std::max(1, static_cast<int>(std::lround(fine_depth / fine)));
  double d = 0, h = fine;
  for (int k = 0; k < n_fine; ++k, d += fine) l.rows.push_back(fine);
  while (d < path_depth * (1 - 1e-9)) {
    h *= ratio;
    l.rows.push_back(h);
    d += h;
  }
  l.path_rows = static_cast<int>(l.rows.size());
  l.rows.push_back(std::max(h * ratio, min_last));
  l.ratio = ratio;
  l.min_last = min_last;
  return l;
}

SurfaceLayer SurfaceLayer::fitted(double room, double extra_rows, const std::string& where) const {
  SurfaceLayer l = *this;
  while (l.depth() + extra_rows * l.rows.back() > room * (1 + 1e-12)) {
    if (l.path_rows <= 1) {
      throw MeshError(where + ": " + std::to_string(room) + " m under the running surface cannot hold a " +
                      std::to_string(rows.front()) + " m contact row and a " + std::to_string(l.rows.back()) +
                      " m transition row (reduce mesh.contact_size_m or mesh.path_size_m)");
    }
    --l.path_rows;
    l.rows.resize(l.path_rows);
    l.rows.push_back(std::max(l.rows.back() * ratio, min_last));
  }
  return l;
}

std::vector<double> cumulative(const std::vector<double>& cells) {
  std::vector<double> pos{0.0};
  for (double c : cells) pos.push_back(pos.back() + c);
  return pos;
}

}  // namespace rw::mesh
