// Calibration: the least-squares fit of M and b0, the CSV samples and the calibration file.

#include <fstream>
#include <random>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "coil_driver/calibration_file.hpp"
#include "coil_driver/calibration_fit.hpp"
#include "core/error.hpp"
#include "core/json_reader.hpp"
#include "tests/coil_driver/coil_fixtures.hpp"
#include "tests/support/temp_dir.hpp"

namespace mmc::coil {
namespace {

using ::testing::HasSubstr;

std::vector<CalibrationSample> synthetic_samples(const FieldModel& truth, int n, double noise_t,
                                                 std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> amps(-5.0, 5.0);
  std::normal_distribution<double> noise(0.0, noise_t);
  std::vector<CalibrationSample> samples;
  for (int i = 0; i < n; ++i) {
    const Vec3 current(amps(rng), amps(rng), amps(rng));
    samples.push_back({current, truth.field(current) + Vec3(noise(rng), noise(rng), noise(rng))});
  }
  return samples;
}

std::filesystem::path write_file(const mmc::testing::TempDir& dir, const std::string& name,
                                 const std::string& text) {
  const auto path = dir.path() / name;
  std::ofstream(path) << text;
  return path;
}

TEST(CalibrationFit, RecoversAKnownModelFromNoisySamples) {
  const FieldModel truth = testing::coupled_model();
  const double sigma = 1e-6;  // 1 µT magnetometer noise
  const CalibrationFit fit = fit_calibration(synthetic_samples(truth, 400, sigma, 7));
  // Standard errors: σ/(std(I)·√n) ≈ 1e-6/(2.9·20) ≈ 1.7e-8 T/A for M and σ/√n = 5e-8 T for
  // b0; the tolerances are about six of them.
  EXPECT_LT((fit.actuation - truth.actuation()).cwiseAbs().maxCoeff(), 1e-7);
  EXPECT_LT((fit.offset - truth.offset()).cwiseAbs().maxCoeff(), 3e-7);
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(fit.rms_residual(k), sigma, 0.15 * sigma);
  EXPECT_EQ(fit.residuals.size(), 400u);
  EXPECT_LT(fit.max_residual, 6.0 * sigma);
  EXPECT_NEAR(fit.condition_number, truth.condition_number(), 0.01);
}

TEST(CalibrationFit, ExactSamplesFitExactly) {
  const FieldModel truth = testing::coupled_model();
  const CalibrationFit fit = fit_calibration(synthetic_samples(truth, 12, 0.0, 8));
  EXPECT_LT((fit.actuation - truth.actuation()).cwiseAbs().maxCoeff(), 1e-17);
  EXPECT_LT(fit.max_residual, 1e-17);
}

TEST(CalibrationFit, SamplesThatDoNotExciteEveryChannelAreRefused) {
  std::vector<CalibrationSample> samples;
  for (int i = 0; i < 20; ++i) samples.push_back({Vec3(i * 0.1, 0.0, 0.0), Vec3(i * 1e-4, 0.0, 0.0)});
  try {
    fit_calibration(samples);
    FAIL() << "fit accepted";
  } catch (const UserError& e) {
    EXPECT_THAT(e.what(), HasSubstr("do not excite every channel"));
  }
  EXPECT_THROW(fit_calibration({samples.begin(), samples.begin() + 3}), UserError);
}

TEST(CalibrationCsv, ReadsColumnsInAnyOrderAndSkipsComments) {
  mmc::testing::TempDir dir;
  const auto path = write_file(dir, "s.csv",
                               "# recorded 2024-06-06\n"
                               "bx, by, bz, ix, iy, iz\n"
                               "\n"
                               "1e-3, 2e-3, 3e-3, 1.0, 2.0, 3.0\n"
                               "# a comment between samples\n"
                               "-1e-3,0,0,-1,0,0\r\n");
  const auto samples = read_calibration_csv(path);
  ASSERT_EQ(samples.size(), 2u);
  EXPECT_EQ(samples[0].current, Vec3(1.0, 2.0, 3.0));
  EXPECT_EQ(samples[0].field, Vec3(1e-3, 2e-3, 3e-3));
  EXPECT_EQ(samples[1].current, Vec3(-1.0, 0.0, 0.0));
}

TEST(CalibrationCsv, ErrorsNameTheFileAndLine) {
  mmc::testing::TempDir dir;
  const auto expect_error = [&](const std::string& text, const std::string& message) {
    const auto path = write_file(dir, "bad.csv", text);
    try {
      read_calibration_csv(path);
      ADD_FAILURE() << "accepted: " << text;
    } catch (const UserError& e) {
      EXPECT_THAT(e.what(), HasSubstr(path.string() + message)) << text;
    }
  };
  expect_error("ix,iy,iz,bx,by\n", ":1: the header lacks column \"bz\"");
  expect_error("ix,iy,iz,bx,by,bz\n1,2,3,4,5\n", ":2: expected 6 values, found 5");
  expect_error("ix,iy,iz,bx,by,bz\n1,2,3,4e-3,5e-3,6e-3\n1,2,x,4e-3,5e-3,6e-3\n",
               ":3: column iz: \"x\" is not a finite number");
  expect_error("ix,iy,iz,bx,by,bz\n1,2,3,4e-3,5e-3,nan\n", ":2: column bz");
  // Finite, but no coil carries it, or a field in mT written as T: refused by name, not as a
  // fit that the rest of the samples cannot determine.
  expect_error("ix,iy,iz,bx,by,bz\n1e308,2,3,4e-3,5e-3,6e-3\n", ":2: column ix: 1e308 is beyond ±100 A");
  expect_error("ix,iy,iz,bx,by,bz\n1,2,3,4e-3,-5,6e-3\n", ":2: column by: -5 is beyond ±1 T");
  expect_error("", ": empty");
  EXPECT_THROW(read_calibration_csv(dir.path() / "missing.csv"), UserError);
}

TEST(CalibrationFile, WrittenFitReadsBackAsTheSameModel) {
  mmc::testing::TempDir dir;
  const CalibrationFit fit = fit_calibration(synthetic_samples(testing::coupled_model(), 50, 1e-6, 9));
  const auto path = dir.path() / "calibration.json";
  write_json_file(path, calibration_json(fit));
  const FieldModel model = read_calibration_file(path);
  EXPECT_EQ(model.actuation(), fit.actuation);
  EXPECT_EQ(model.offset(), fit.offset);
}

TEST(CalibrationFile, UnusableMatrixIsAnErrorNamingThePath) {
  mmc::testing::TempDir dir;
  const auto path = write_file(dir, "c.json",
                               R"({"matrix": [[1e-3, 0, 0], [0, 1e-3, 0], [0, 0, 1e-8]], "offset": [0, 0, 0]})");
  try {
    read_calibration_file(path);
    FAIL() << "accepted";
  } catch (const UserError& e) {
    EXPECT_THAT(e.what(), HasSubstr(path.string() + ": /matrix: the actuation matrix is ill-conditioned: condition number 1e+05"));
  }
}

}  // namespace
}  // namespace mmc::coil
