#include "cases/contact_report/contact_patch.hpp"

#include "kernels/constitutive.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace rw {

namespace {

struct RailFrame {
  double c, s;  // cos, sin of the cant
  double v(double y, double z) const { return y * c - z * s; }
  double w(double y, double z) const { return y * s + z * c; }
};

struct CrownNode {
  double x, v, w;
};

}  // namespace

// p^2 = c0 + c1 X + c2 V + c3 X^2 + c4 V^2 in coordinates centred on the samples'
// pressure-weighted centre (x0, v0) and scaled to millimetres (conditioning); Hertz's
// ellipse completes the squares.
HertzEllipseFit fit_hertz_ellipse(std::span<const PressureSample> samples, double floor) {
  std::vector<const PressureSample*> used;
  double sf = 0, sx = 0, sv = 0, p_max = 0;
  for (const PressureSample& n : samples) {
    if (!(n.p >= floor) || !(n.p > 0)) continue;
    used.push_back(&n);
    sf += n.p, sx += n.p * n.x, sv += n.p * n.v;
    p_max = std::max(p_max, n.p);
  }
  if (used.size() < 10)
    throw std::runtime_error("contact patch: only " + std::to_string(used.size()) + " nodes carry more than " +
                             std::to_string(floor * 1e-6) + " MPa (expected at least 10: refine mesh.contact_size_m)");
  const double x0 = sx / sf, v0 = sv / sf;
  // Normal equations of the 5-parameter linear model, solved by Gaussian elimination
  // with partial pivoting (centred, millimetre coordinates keep them well conditioned).
  std::array<std::array<double, 6>, 5> m{};
  const double ps = 1.0 / p_max;
  for (const PressureSample* n : used) {
    const double X = (n->x - x0) * 1e3, V = (n->v - v0) * 1e3, q = n->p * ps;
    const double row[5] = {1.0, X, V, X * X, V * V};
    for (int i = 0; i < 5; ++i) {
      for (int j = 0; j < 5; ++j) m[i][j] += row[i] * row[j];
      m[i][5] += row[i] * q * q;
    }
  }
  for (int k = 0; k < 5; ++k) {
    int piv = k;
    for (int i = k + 1; i < 5; ++i)
      if (std::abs(m[i][k]) > std::abs(m[piv][k])) piv = i;
    std::swap(m[k], m[piv]);
    if (m[k][k] == 0) throw std::runtime_error("contact patch: the pressure fit is singular (nodes on a line)");
    for (int i = k + 1; i < 5; ++i) {
      const double f = m[i][k] / m[k][k];
      for (int j = k; j < 6; ++j) m[i][j] -= f * m[k][j];
    }
  }
  std::array<double, 5> c{};
  for (int i = 4; i >= 0; --i) {
    double v = m[i][5];
    for (int j = i + 1; j < 5; ++j) v -= m[i][j] * c[j];
    c[i] = v / m[i][i];
  }
  if (!(c[3] < 0) || !(c[4] < 0))
    throw std::runtime_error("contact patch: the pressure fit is not an ellipse (x^2 coefficient " +
                             std::to_string(c[3]) + ", v^2 coefficient " + std::to_string(c[4]) +
                             "; expected both negative)");
  const double Xc = -c[1] / (2 * c[3]), Vc = -c[2] / (2 * c[4]);
  const double p0sq = c[0] - c[3] * Xc * Xc - c[4] * Vc * Vc;
  if (!(p0sq > 0)) throw std::runtime_error("contact patch: the pressure fit has no positive peak");
  HertzEllipseFit f;
  f.xc = x0 + Xc * 1e-3;
  f.vc = v0 + Vc * 1e-3;
  f.a = std::sqrt(p0sq / -c[3]) * 1e-3;
  f.b = std::sqrt(p0sq / -c[4]) * 1e-3;
  f.p0 = std::sqrt(p0sq) * p_max;
  double sq = 0;
  for (const PressureSample* n : used) {
    const double r = 1 - std::pow((n->x - f.xc) / f.a, 2) - std::pow((n->v - f.vc) / f.b, 2);
    const double e = f.p0 * std::sqrt(std::max(r, 0.0)) - n->p;
    sq += e * e;
  }
  f.rms = std::sqrt(sq / static_cast<double>(used.size())) / p_max;
  f.samples = static_cast<int>(used.size());
  return f;
}

ContactPatch measure_contact_patch(const TrackModel& tm) {
  const Domain& d = *tm.domain;
  const NodeState& nd = d.nodes;
  const ContactInterface& contact = *tm.contact;
  const RailFrame fr{std::cos(tm.mesh.rail_cant_rad), std::sin(tm.mesh.rail_cant_rad)};
  ContactPatch r;

  const ContactOutput& o = contact.output();
  r.normal_force = o.normal_force[1];
  r.force = std::hypot(r.normal_force[0], r.normal_force[1], r.normal_force[2]);
  r.vertical_force = o.normal_force[0][2] + o.tangential_force[0][2];
  r.max_penetration = o.max_penetration;

  std::vector<double> p(nd.count, 0.0);
  contact.nodalPressure(p);
  const SurfaceTopology& top = contact.surface(1);
  std::vector<PressureSample> nodes;
  for (std::int32_t n : top.nodes) {
    if (!(p[n] > 0)) continue;
    nodes.push_back({nd.x0[n], fr.v(nd.y0[n], nd.z0[n]), p[n]});
    r.p_max = std::max(r.p_max, p[n]);
  }
  r.nodes_in_contact = static_cast<std::int32_t>(nodes.size());
  if (nodes.empty()) throw std::runtime_error("contact patch: no rail-top node is in contact");

  const HertzEllipseFit f = fit_hertz_ellipse(nodes, kPatchFitFloor * r.p_max);
  r.centre_x = f.xc, r.centre_v = f.vc, r.a = f.a, r.b = f.b, r.p0_fit = f.p0, r.fit_rms = f.rms;
  r.nodes_fitted = f.samples;
  const auto inside = [&](double x, double v) {
    return std::pow((x - f.xc) / f.a, 2) + std::pow((v - f.vc) / f.b, 2) <= 1.0;
  };

  // Mesh spacing under the patch: rail-top quad edges with both ends inside the ellipse.
  double lx = 0, lv = 0;
  int nx = 0, nv = 0;
  for (const auto& quad : tm.mesh.surfaces.at("rail_top").quads)
    for (int k = 0; k < 4; ++k) {
      const std::int32_t i = quad[k], j = quad[(k + 1) % 4];
      const double xi = nd.x0[i], vi = fr.v(nd.y0[i], nd.z0[i]), xj = nd.x0[j], vj = fr.v(nd.y0[j], nd.z0[j]);
      if (!inside(xi, vi) || !inside(xj, vj)) continue;
      if (std::abs(xj - xi) > std::abs(vj - vi)) lx += std::abs(xj - xi), ++nx;
      else lv += std::abs(vj - vi), ++nv;
    }
  r.spacing_x = nx ? lx / nx : 0.0;
  r.spacing_v = nv ? lv / nv : 0.0;

  // Crown height under the patch: the rail-top nodes in and around it.
  std::vector<CrownNode> crown;
  for (std::int32_t n : top.nodes) {
    const double x = nd.x0[n], v = fr.v(nd.y0[n], nd.z0[n]);
    if (std::abs(x - f.xc) <= 2 * f.a && std::abs(v - f.vc) <= 2 * f.b) crown.push_back({x, v, fr.w(nd.y0[n], nd.z0[n])});
  }
  for (std::size_t b = 0; b < tm.mesh.blocks.size(); ++b) {
    const mesh::Index mat = tm.mesh.blocks[b].material;
    if (mat != mesh::kRailSteel && mat != mesh::kWeldMetal) continue;
    const HexBlock& blk = d.blocks[b];
    for (std::size_t e = 0; e < blk.count; ++e) {
      double cx = 0, cy = 0, cz = 0;
      for (int k = 0; k < 8; ++k) {
        const std::int32_t n = blk.conn[k][e];
        cx += nd.x0[n] / 8, cy += nd.y0[n] / 8, cz += nd.z0[n] / 8;
      }
      const double cv = fr.v(cy, cz);
      if (!inside(cx, cv)) continue;
      const double t[6] = {blk.sxx[e], blk.syy[e], blk.szz[e], blk.sxy[e], blk.syz[e], blk.szx[e]};
      double dev[6], mean;
      const double vm = vonMises(t, dev, mean);
      r.plastic_strain_max = std::max(r.plastic_strain_max, static_cast<double>(blk.eps_p[e]));
      if (vm <= r.vm_max) continue;
      double best = std::numeric_limits<double>::infinity(), w_top = 0;
      for (const CrownNode& c : crown) {
        const double dd = std::hypot(c.x - cx, c.v - cv);
        if (dd < best) best = dd, w_top = c.w;
      }
      r.vm_max = vm;
      r.vm_depth = w_top - fr.w(cy, cz);
      r.vm_element = mesh_element(tm, b, e);
    }
  }
  return r;
}

}  // namespace rw
