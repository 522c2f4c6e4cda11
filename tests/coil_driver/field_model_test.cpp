// The field model B = M·I + b0: Helmholtz gains, the round trip, and refused matrices.

#include <random>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "coil_driver/field_model.hpp"
#include "tests/coil_driver/coil_fixtures.hpp"

namespace mmc::coil {
namespace {

using ::testing::HasSubstr;

TEST(FieldModel, HelmholtzGainIsTheTextbookFormula) {
  // (4/5)^(3/2) = 0.7155417527999327; 100 turns, 0.1 m radius.
  const double expected = 0.7155417527999327 * 1.25663706212e-6 * 100.0 / 0.1;
  EXPECT_NEAR(helmholtz_gain({100.0, 0.1}), expected, 1e-18);
  const Mat3 m = helmholtz_actuation({{{100.0, 0.1}, {50.0, 0.1}, {100.0, 0.2}}});
  EXPECT_NEAR(m(1, 1), expected / 2.0, 1e-18);
  EXPECT_NEAR(m(2, 2), expected / 2.0, 1e-18);
  EXPECT_EQ(m(0, 1), 0.0);
}

TEST(FieldModel, FieldToCurrentsToFieldRoundTrips) {
  const FieldModel model = testing::coupled_model();
  std::mt19937_64 rng(6);
  std::uniform_real_distribution<double> field(-5e-3, 5e-3);
  for (int i = 0; i < 1000; ++i) {
    const Vec3 b(field(rng), field(rng), field(rng));
    const Vec3 current = model.currents(b);
    // Tolerance: a few ulps of the millitesla field, times the condition number (~1.3).
    EXPECT_LT((model.field(current) - b).norm(), 1e-17) << "field " << b.transpose();
    EXPECT_LT((model.currents(model.field(current)) - current).norm(), 1e-13);
  }
}

TEST(FieldModel, ZeroFieldNeedsCurrentsThatCancelTheOffset) {
  const FieldModel model = testing::coupled_model();
  EXPECT_LT(model.field(model.currents(Vec3::Zero())).norm(), 1e-20);
  EXPECT_GT(model.currents(Vec3::Zero()).norm(), 0.01);  // 50 µT offset at ~1 mT/A
}

TEST(FieldModel, SingularMatrixIsRefused) {
  Mat3 m = Mat3::Identity() * 1e-3;
  m.row(2) = m.row(0);  // z channel makes the same field as x
  const auto problem = field_model_problem(m, Vec3::Zero());
  ASSERT_TRUE(problem);
  EXPECT_THAT(*problem, HasSubstr("singular"));
  EXPECT_THROW(FieldModel(m, Vec3::Zero()), std::invalid_argument);
}

TEST(FieldModel, IllConditionedMatrixIsRefusedNamingTheConditionNumber) {
  const Mat3 m = Vec3(1e-3, 1e-3, 1e-7).asDiagonal();  // a nearly dead z channel
  const auto problem = field_model_problem(m, Vec3::Zero());
  ASSERT_TRUE(problem);
  EXPECT_THAT(*problem, HasSubstr("condition number 1e+04"));
  EXPECT_NEAR(condition_number(m), 1e4, 1e-8);
  // Just inside the limit is accepted.
  EXPECT_FALSE(field_model_problem(Vec3(1e-3, 1e-3, 1.01e-6).asDiagonal(), Vec3::Zero()));
}

TEST(FieldModel, NonFiniteEntriesAreRefused) {
  Mat3 m = Mat3::Identity() * 1e-3;
  m(0, 1) = std::nan("");
  EXPECT_THAT(*field_model_problem(m, Vec3::Zero()), HasSubstr("non-finite"));
  EXPECT_THAT(*field_model_problem(Mat3::Identity(), Vec3(0, INFINITY, 0)), HasSubstr("offset"));
}

}  // namespace
}  // namespace mmc::coil
