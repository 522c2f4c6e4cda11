#pragma once
// The two fits of the study (docs/study.md): logistic regression for success and least squares
// for log planning time, each with a ridge penalty and Wald standard errors.
//
// Column 0 of the design matrix is the intercept and is not penalised. The other columns are
// meant to be standardised (mean 0, standard deviation 1), so that one penalty fits them all and
// a coefficient is the effect of one standard deviation. The penalty λ·|b|²/2 keeps the fits
// finite where features are collinear (n, perimeter and the target's box grow together) or
// where a feature separates successes from failures outright; it pulls coefficients slightly
// toward zero, by about λ/(λ + information) of their size.
//
// Logistic: Newton–Raphson on the penalised log-likelihood (iteratively reweighted least
// squares), from b = 0, until no coefficient moves by more than 1e-9; standard errors are the
// roots of the diagonal of the inverse penalised information XᵀWX + λP at the optimum.
// Least squares: b = (XᵀX + λP)⁻¹Xᵀy, with the sandwich covariance σ²·A⁻¹XᵀXA⁻¹ (A = XᵀX + λP)
// and σ² the residual variance on n − p degrees of freedom.

#include <cstddef>

#include <Eigen/Core>

namespace mmc::tools {

struct RegressionFit {
  Eigen::VectorXd coefficients;     // one per column of the design matrix
  Eigen::VectorXd standard_errors;  // Wald
  bool converged = true;            // the logistic iteration met its tolerance
  int iterations = 0;
  double r_squared = 0.0;           // least squares: share of the variance explained
  std::size_t observations = 0;
};

/// Fits P(y = 1) = 1 / (1 + exp(−X·b)) to outcomes `y` of 0 and 1.
RegressionFit fit_logistic(const Eigen::MatrixXd& x, const Eigen::VectorXd& y, double ridge);

/// Fits y ≈ X·b.
RegressionFit fit_least_squares(const Eigen::MatrixXd& x, const Eigen::VectorXd& y, double ridge);

}  // namespace mmc::tools
