#include "tools/analysis/study/regression.hpp"

#include <cassert>
#include <cmath>

#include <Eigen/Cholesky>

namespace mmc::tools {
namespace {

// σ(X·b), the modelled probabilities.
Eigen::VectorXd probabilities(const Eigen::MatrixXd& x, const Eigen::VectorXd& b) {
  return (1.0 / (1.0 + (-(x * b)).array().exp())).matrix();
}

// λ on the diagonal of every column but the intercept's.
Eigen::MatrixXd penalty(Eigen::Index columns, double ridge) {
  Eigen::MatrixXd p = Eigen::MatrixXd::Identity(columns, columns) * ridge;
  if (columns > 0) p(0, 0) = 0.0;
  return p;
}

}  // namespace

RegressionFit fit_logistic(const Eigen::MatrixXd& x, const Eigen::VectorXd& y, double ridge) {
  assert(x.rows() == y.size());
  const Eigen::MatrixXd p = penalty(x.cols(), ridge);
  RegressionFit fit;
  fit.observations = static_cast<std::size_t>(x.rows());
  Eigen::VectorXd b = Eigen::VectorXd::Zero(x.cols());
  Eigen::MatrixXd information = p;
  fit.converged = false;
  constexpr int kMaxIterations = 100;
  for (fit.iterations = 1; fit.iterations <= kMaxIterations; ++fit.iterations) {
    const Eigen::VectorXd probability = probabilities(x, b);
    const Eigen::VectorXd weight = (probability.array() * (1.0 - probability.array())).matrix();
    information = x.transpose() * weight.asDiagonal() * x + p;
    const Eigen::VectorXd gradient = x.transpose() * (y - probability) - p * b;
    const Eigen::VectorXd step = information.ldlt().solve(gradient);
    b += step;
    if (step.lpNorm<Eigen::Infinity>() < 1e-9) {
      fit.converged = true;
      break;
    }
  }
  // The information at the final coefficients.
  const Eigen::VectorXd probability = probabilities(x, b);
  information = x.transpose() * (probability.array() * (1.0 - probability.array())).matrix().asDiagonal() * x + p;
  fit.coefficients = b;
  fit.standard_errors = information.ldlt().solve(Eigen::MatrixXd::Identity(x.cols(), x.cols())).diagonal().cwiseSqrt();
  return fit;
}

RegressionFit fit_least_squares(const Eigen::MatrixXd& x, const Eigen::VectorXd& y, double ridge) {
  assert(x.rows() == y.size());
  const Eigen::MatrixXd gram = x.transpose() * x;
  const Eigen::LDLT<Eigen::MatrixXd> a(gram + penalty(x.cols(), ridge));
  RegressionFit fit;
  fit.observations = static_cast<std::size_t>(x.rows());
  fit.coefficients = a.solve(x.transpose() * y);
  const Eigen::VectorXd residual = y - x * fit.coefficients;
  const double dof = static_cast<double>(x.rows() - x.cols());
  const double variance = dof > 0 ? residual.squaredNorm() / dof : 0.0;
  const Eigen::MatrixXd a_inverse = a.solve(Eigen::MatrixXd::Identity(x.cols(), x.cols()));
  fit.standard_errors = (variance * a_inverse * gram * a_inverse).diagonal().cwiseSqrt();
  const double total = (y.array() - y.mean()).matrix().squaredNorm();
  fit.r_squared = total > 0 ? 1.0 - residual.squaredNorm() / total : 0.0;
  return fit;
}

}  // namespace mmc::tools
