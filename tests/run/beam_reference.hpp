// Test reference, independent of the solver: static deflection of an Euler-Bernoulli
// beam (bending stiffness EI, free ends on [x0, x1]) on discrete linear springs
// (Zimmermann's discretely supported rail), under a point load P at xp, by cubic
// Hermite beam elements of length <= h with the springs and the load at element
// nodes (the node nearest to each given x). Returns the deflection (down positive)
// at xp [m]. Also the continuous-foundation (Winkler) value P beta / (2 k),
// k = spring / spacing, beta = (k / 4 EI)^(1/4), for orientation.
#pragma once

#include <Eigen/Sparse>

#include <cmath>
#include <vector>

namespace rw::test {

struct SpringAt {
  double x, k;  // [m], [N/m]
};

inline double discrete_beam_deflection(double ei, double x0, double x1, const std::vector<SpringAt>& springs, double xp,
                                       double p, double h = 0.005) {
  const int ne = static_cast<int>(std::ceil((x1 - x0) / h));
  const double le = (x1 - x0) / ne;
  const int ndof = 2 * (ne + 1);
  std::vector<Eigen::Triplet<double>> t;
  const double c = ei / (le * le * le);
  const double ke[4][4] = {{12 * c, 6 * le * c, -12 * c, 6 * le * c},
                           {6 * le * c, 4 * le * le * c, -6 * le * c, 2 * le * le * c},
                           {-12 * c, -6 * le * c, 12 * c, -6 * le * c},
                           {6 * le * c, 2 * le * le * c, -6 * le * c, 4 * le * le * c}};
  for (int e = 0; e < ne; ++e)
    for (int i = 0; i < 4; ++i)
      for (int j = 0; j < 4; ++j) t.emplace_back(2 * e + i, 2 * e + j, ke[i][j]);
  const auto node = [&](double x) { return static_cast<int>(std::lround((x - x0) / le)); };
  for (const SpringAt& s : springs) t.emplace_back(2 * node(s.x), 2 * node(s.x), s.k);
  Eigen::SparseMatrix<double> k(ndof, ndof);
  k.setFromTriplets(t.begin(), t.end());
  Eigen::VectorXd f = Eigen::VectorXd::Zero(ndof);
  f[2 * node(xp)] = p;
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver(k);
  const Eigen::VectorXd w = solver.solve(f);
  return w[2 * node(xp)];
}

inline double winkler_deflection(double ei, double k_per_m, double p) {
  const double beta = std::pow(k_per_m / (4 * ei), 0.25);
  return p * beta / (2 * k_per_m);
}

}  // namespace rw::test
