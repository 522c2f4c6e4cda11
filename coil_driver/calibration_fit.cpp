#include "coil_driver/calibration_fit.hpp"

#include <Eigen/SVD>

#include "coil_driver/field_model.hpp"
#include "core/error.hpp"

namespace mmc::coil {
namespace {

// Relative singular value below which the design matrix counts as rank-deficient.
constexpr double kRankTolerance = 1e-9;

}  // namespace

CalibrationFit fit_calibration(const std::vector<CalibrationSample>& samples) {
  const auto n = static_cast<Eigen::Index>(samples.size());
  if (n < 4) {
    throw UserError("calibration: " + std::to_string(n) +
                    " samples cannot determine M and b0 (at least 4 needed, many more advised)");
  }
  Eigen::MatrixXd design(n, 4);
  Eigen::MatrixXd measured(n, 3);
  for (Eigen::Index i = 0; i < n; ++i) {
    design.row(i) << samples[i].current.transpose(), 1.0;
    measured.row(i) = samples[i].field.transpose();
  }
  // Jacobi: accurate for four columns, and a third of BDCSVD's compile time.
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(design, Eigen::ComputeThinU | Eigen::ComputeThinV);
  const Eigen::VectorXd& s = svd.singularValues();
  if (!(s(3) > kRankTolerance * s(0))) {
    throw UserError("calibration: the sampled currents do not excite every channel "
                    "independently (the fit is rank-deficient); record samples that vary each "
                    "coil on its own");
  }
  const Eigen::MatrixXd solution = svd.solve(measured);  // 4×3: [Mᵀ; b₀ᵀ]
  CalibrationFit fit;
  fit.actuation = solution.topRows(3).transpose();
  fit.offset = solution.row(3).transpose();
  if (const auto problem = field_model_problem(fit.actuation, fit.offset)) {
    throw UserError("calibration: " + *problem);
  }
  fit.condition_number = condition_number(fit.actuation);
  const Eigen::MatrixXd residuals = measured - design * solution;
  Vec3 sum_sq = Vec3::Zero();
  for (Eigen::Index i = 0; i < n; ++i) {
    const Vec3 r = residuals.row(i).transpose();
    fit.residuals.push_back(r);
    sum_sq += r.cwiseAbs2();
    fit.max_residual = std::max(fit.max_residual, r.norm());
  }
  fit.rms_residual = (sum_sq / static_cast<double>(n)).cwiseSqrt();
  return fit;
}

}  // namespace mmc::coil
