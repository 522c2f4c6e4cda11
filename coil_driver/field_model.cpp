#include "coil_driver/field_model.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

#include <Eigen/LU>
#include <Eigen/SVD>
#include <fmt/format.h>

namespace mmc::coil {

double helmholtz_gain(const HelmholtzPair& pair) {
  return std::pow(0.8, 1.5) * kMu0 * pair.turns / pair.radius;
}

double condition_number(const Mat3& m) {
  const Eigen::JacobiSVD<Mat3> svd(m);
  const Vec3& s = svd.singularValues();  // sorted, largest first
  if (!(s(2) > 0.0)) return std::numeric_limits<double>::infinity();
  return s(0) / s(2);
}

std::optional<std::string> field_model_problem(const Mat3& actuation, const Vec3& offset) {
  if (!actuation.allFinite()) return "the actuation matrix has a non-finite entry";
  if (!offset.allFinite()) return "the field offset has a non-finite entry";
  const double cond = condition_number(actuation);
  if (std::isinf(cond)) return "the actuation matrix is singular (condition number infinite)";
  if (cond > kMaxConditionNumber) {
    return fmt::format("the actuation matrix is ill-conditioned: condition number {:.3g} exceeds {:.0f}", cond,
                       kMaxConditionNumber);
  }
  return std::nullopt;
}

FieldModel::FieldModel(const Mat3& actuation, const Vec3& offset)
    : actuation_(actuation), offset_(offset) {
  if (const auto problem = field_model_problem(actuation, offset)) {
    throw std::invalid_argument("FieldModel: " + *problem);
  }
  inverse_ = actuation_.inverse();
  condition_number_ = mmc::coil::condition_number(actuation_);
}

Mat3 helmholtz_actuation(const std::array<HelmholtzPair, kChannels>& pairs) {
  Mat3 m = Mat3::Zero();
  for (int k = 0; k < kChannels; ++k) m(k, k) = helmholtz_gain(pairs[k]);
  return m;
}

}  // namespace mmc::coil
