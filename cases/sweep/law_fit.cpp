#include "cases/sweep/law_fit.hpp"

#include "cases/sweep/json_text.hpp"

// GCC 12 reports -Wmaybe-uninitialized inside Eigen's AVX-512 packet code
// (false positives in Householder products and reductions); silenced for Eigen only.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include <Eigen/Dense>
#pragma GCC diagnostic pop

#include <cmath>
#include <cstdio>
#include <set>

namespace rw::sweep {

namespace {

constexpr int kTerms = 4;

}  // namespace

LawFit fit_law(const std::string& quantity, std::vector<FitPoint> points) {
  LawFit fit;
  fit.quantity = quantity;
  fit.points = std::move(points);
  const int n = static_cast<int>(fit.points.size());
  std::set<double> depths, speeds;
  for (const FitPoint& p : fit.points) {
    depths.insert(p.depth_mm);
    speeds.insert(p.speed_kmh);
  }
  if (n <= kTerms) {
    fit.reason = std::to_string(n) + " complete run" + (n == 1 ? "" : "s") + " with " + quantity +
                 " in the speed range (need at least 5 to fit 4 coefficients with standard errors)";
    return fit;
  }
  if (depths.size() < 2 || speeds.size() < 2) {
    fit.reason = "the runs span " + std::to_string(depths.size()) + " weld depth(s) and " +
                 std::to_string(speeds.size()) + " speed(s) (need at least 2 of each)";
    return fit;
  }
  Eigen::MatrixXd X(n, kTerms);
  Eigen::VectorXd y(n);
  for (int i = 0; i < n; ++i) {
    const FitPoint& p = fit.points[static_cast<std::size_t>(i)];
    X(i, 0) = 1.0;
    X(i, 1) = p.depth_mm;
    X(i, 2) = p.speed_kmh;
    X(i, 3) = p.depth_mm * p.speed_kmh;
    y(i) = p.force_kN;
  }
  const Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(X);
  if (qr.rank() < kTerms) {
    fit.reason = "the design matrix [1, D, V, D V] has rank " + std::to_string(qr.rank()) + " < 4";
    return fit;
  }
  const Eigen::VectorXd beta = qr.solve(y);
  const Eigen::VectorXd residual = y - X * beta;
  double mean = 0, tss = 0;
  for (int i = 0; i < n; ++i) mean += y(i) / n;
  for (int i = 0; i < n; ++i) {
    fit.rss_kN2 += residual(i) * residual(i);
    tss += (y(i) - mean) * (y(i) - mean);
  }
  if (tss > 0) fit.R = std::sqrt(std::max(0.0, 1.0 - fit.rss_kN2 / tss));
  // X P = Q R, so (X^T X)^-1 = P R^-1 R^-T P^T.
  const Eigen::MatrixXd r = qr.matrixR().topLeftCorner(kTerms, kTerms).triangularView<Eigen::Upper>();
  const Eigen::MatrixXd r_inv =
      r.triangularView<Eigen::Upper>().solve(Eigen::MatrixXd::Identity(kTerms, kTerms));
  const Eigen::MatrixXd cov_unit = qr.colsPermutation() * (r_inv * r_inv.transpose()) *
                                   qr.colsPermutation().transpose();
  const double s2 = fit.rss_kN2 / (n - kTerms);
  for (int k = 0; k < kTerms; ++k) {
    fit.coef[static_cast<std::size_t>(k)] = beta(k);
    fit.std_error[static_cast<std::size_t>(k)] = std::sqrt(s2 * cov_unit(k, k));
  }
  for (int i = 0; i < n; ++i) fit.residual_kN.push_back(residual(i));
  fit.fitted = true;
  return fit;
}

std::string law_text(const LawFit& fit) {
  if (!fit.fitted) return fit.quantity + ": not fitted: " + fit.reason;
  char buf[256];
  const auto& c = fit.coef;
  std::snprintf(buf, sizeof buf, "%s = %.4g %+.4g D %+.4g V %+.4g D V  (kN; D in mm, V in km/h), ", fit.quantity.c_str(),
                c[0], c[1], c[2], c[3]);
  std::string s = buf;
  if (fit.R) {
    std::snprintf(buf, sizeof buf, "R = %.4f", *fit.R);
    s += buf;
  } else {
    s += "R undefined (all runs give the same value)";
  }
  return s + ", " + std::to_string(fit.points.size()) + " runs";
}

std::string fit_json(const std::vector<LawFit>& fits, double min_speed_kmh) {
  static const char* names[kTerms] = {"a_kN", "b_kN_per_mm", "c_kN_per_kmh", "d_kN_per_mm_kmh"};
  std::string s = "{\n  \"format\": \"railweld-fit-1\",\n  \"law\": \"F = a + b*D + c*V + d*D*V (F in kN, D weld depth "
                  "delta2 in mm, V speed in km/h)\",\n  \"min_speed_kmh\": " +
                  json_number(min_speed_kmh) + ",\n  \"fits\": [";
  for (std::size_t f = 0; f < fits.size(); ++f) {
    const LawFit& fit = fits[f];
    s += std::string(f ? "," : "") + "\n    {\n      \"quantity\": " + json_string(fit.quantity) +
         ",\n      \"fitted\": " + (fit.fitted ? "true" : "false") +
         ",\n      \"reason\": " + (fit.fitted ? "null" : json_string(fit.reason)) +
         ",\n      \"runs\": " + std::to_string(fit.points.size());
    if (fit.fitted) {
      s += ",\n      \"coefficients\": {";
      for (int k = 0; k < kTerms; ++k)
        s += std::string(k ? ", " : "") + json_string(names[k]) + ": " + json_number(fit.coef[static_cast<std::size_t>(k)]);
      s += "},\n      \"standard_errors\": {";
      for (int k = 0; k < kTerms; ++k)
        s += std::string(k ? ", " : "") + json_string(names[k]) + ": " +
             json_number(fit.std_error[static_cast<std::size_t>(k)]);
      s += "},\n      \"R\": " + json_number(fit.R) + ",\n      \"rss_kN2\": " + json_number(fit.rss_kN2);
    }
    s += ",\n      \"points\": [";
    for (std::size_t i = 0; i < fit.points.size(); ++i) {
      const FitPoint& p = fit.points[i];
      s += std::string(i ? "," : "") + "\n        {\"run\": " + json_string(p.id) +
           ", \"depth_mm\": " + json_number(p.depth_mm) + ", \"speed_kmh\": " + json_number(p.speed_kmh) +
           ", \"measured_kN\": " + json_number(p.force_kN);
      if (fit.fitted)
        s += ", \"fitted_kN\": " + json_number(fit.eval(p.depth_mm, p.speed_kmh)) +
             ", \"residual_kN\": " + json_number(fit.residual_kN[i]);
      s += "}";
    }
    s += std::string(fit.points.empty() ? "" : "\n      ") + "]\n    }";
  }
  return s + "\n  ]\n}\n";
}

}  // namespace rw::sweep
