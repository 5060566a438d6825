// The sweep's fitted peak-force law, F = a + b D + c V + d D V (D weld depth
// in mm, V speed in km/h, F in kN), by linear least squares (Eigen's
// column-pivoting Householder QR) over given run results, with the
// coefficients' standard errors (s^2 (X^T X)^-1, s^2 = RSS / (n - 4)), the
// multiple correlation coefficient R = sqrt(1 - RSS / TSS) and each run's
// residual (measured - fitted). A fit is refused, with the reason, when the
// data cannot determine the four coefficients and their errors (fewer than
// 5 points or rank-deficient: fewer than 2 depths or 2 speeds). Owned values.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

namespace rw::sweep {

struct FitPoint {
  std::string id;        // run id
  double depth_mm = 0;   // D
  double speed_kmh = 0;  // V
  double force_kN = 0;   // F
};

struct LawFit {
  std::string quantity;                // "F_max" or "P2"
  std::vector<FitPoint> points;        // the data, in the order given
  bool fitted = false;
  std::string reason;                  // why not fitted (one line), "" when fitted
  std::array<double, 4> coef{};        // a [kN], b [kN/mm], c [kN/(km/h)], d [kN/(mm km/h)]
  std::array<double, 4> std_error{};
  std::optional<double> R;             // null when the data have no spread (TSS = 0)
  double rss_kN2 = 0;                  // residual sum of squares [kN^2]
  std::vector<double> residual_kN;     // per point, measured - fitted

  double eval(double depth_mm, double speed_kmh) const {
    return coef[0] + coef[1] * depth_mm + coef[2] * speed_kmh + coef[3] * depth_mm * speed_kmh;
  }
};

LawFit fit_law(const std::string& quantity, std::vector<FitPoint> points);

// "F_max = 12.3 + 45.6 D + 0.123 V + 0.456 D V  (kN; D in mm, V in km/h), R = 0.998"
std::string law_text(const LawFit& fit);

// fit.json: {"format": "railweld-fit-1", "law": ..., "min_speed_kmh": .., "fits": [...]}.
std::string fit_json(const std::vector<LawFit>& fits, double min_speed_kmh);

}  // namespace rw::sweep
