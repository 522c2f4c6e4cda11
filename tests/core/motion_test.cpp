#include <cmath>

#include <gtest/gtest.h>

#include "core/field_trajectory.hpp"
#include "core/motion.hpp"

namespace mmc {
namespace {

constexpr double kDeg = radians(1.0);

TEST(Motion, CostIsTheLiteratureMetric) {
  EXPECT_DOUBLE_EQ(cost(Rotate{-0.5}), 0.5);
  EXPECT_DOUBLE_EQ(cost(PivotWalk{0.3, 4}), 2.4);
  EXPECT_DOUBLE_EQ(cost(PivotWalk{-0.3, 1}), 0.6);
  EXPECT_DOUBLE_EQ(cost(Wait{3.0}), 0.0);
  EXPECT_DOUBLE_EQ(cost(SetElevation{Elevation::kSouthUp}), 0.0);
  EXPECT_DOUBLE_EQ(total_cost({Rotate{1.0}, PivotWalk{0.5, 2}, Wait{1.0}}), 3.0);
}

TEST(Motion, StepsCountRotationsAndCyclesApart) {
  const StepCount steps = count_steps({Rotate{0.2}, PivotWalk{0.3, 4}, Wait{1.0}, Rotate{-0.1},
                                       SetElevation{Elevation::kSouthUp}, PivotWalk{-0.2, 1}});
  EXPECT_EQ(steps.rotations, 2);
  EXPECT_EQ(steps.cycles, 5);
  EXPECT_EQ(steps.total(), 7);
  EXPECT_EQ(count_steps({Wait{2.0}}).total(), 0);
}

// Consecutive samples with the same elevation, and how far the azimuth moved during them.
struct Phase {
  Elevation elevation;
  double turn;
  double duration;
};

std::vector<Phase> phases_of(const FieldTrajectory& t) {
  std::vector<Phase> phases;
  const auto& s = t.samples();
  for (std::size_t i = 0; i + 1 < s.size(); ++i) {
    const double turn = s[i + 1].field.azimuth - s[i].field.azimuth;
    const double dt = s[i + 1].time - s[i].time;
    if (phases.empty() || phases.back().elevation != s[i].field.elevation) {
      if (dt == 0.0 && turn == 0.0) continue;  // the instant of an elevation change
      phases.push_back({s[i].field.elevation, 0.0, 0.0});
    }
    phases.back().turn += turn;
    phases.back().duration += dt;
  }
  return phases;
}

TEST(FieldTrajectory, PivotWalkCycleHasTheSixPhasesOfTheDefinition) {
  const TrajectoryOptions options{kPi / 8, 60.0};
  const double alpha = 40 * kDeg;
  const FieldTrajectory t = expand({PivotWalk{alpha, 1}}, {0.25, Elevation::kNeutral}, options);
  const auto phases = phases_of(t);
  ASSERT_EQ(phases.size(), 3u);
  EXPECT_EQ(phases[0].elevation, Elevation::kSouthUp);
  EXPECT_NEAR(phases[0].turn, -alpha / 2, 1e-12);
  EXPECT_EQ(phases[1].elevation, Elevation::kNorthUp);
  EXPECT_NEAR(phases[1].turn, alpha, 1e-12);
  EXPECT_EQ(phases[2].elevation, Elevation::kSouthUp);
  EXPECT_NEAR(phases[2].turn, -alpha / 2, 1e-12);
  // Each turn lasts the whole sample periods that cover it at the speed limit.
  const auto periods = [&](double turn) { return std::ceil(turn / options.max_angular_speed * options.sample_rate); };
  EXPECT_NEAR(phases[1].duration, periods(alpha) / options.sample_rate, 1e-12);
  EXPECT_NEAR(t.duration(), (2 * periods(alpha / 2) + periods(alpha)) / options.sample_rate, 1e-12);
  // Back to neutral at the start azimuth.
  EXPECT_EQ(t.samples().back().field.elevation, Elevation::kNeutral);
  EXPECT_NEAR(t.samples().back().field.azimuth, 0.25, 1e-12);
  // The elevation changes in the order lift south, flip, flip, neutral.
  std::vector<Elevation> order;
  for (const FieldSample& s : t.samples()) {
    if (order.empty() || order.back() != s.field.elevation) order.push_back(s.field.elevation);
  }
  EXPECT_EQ(order, (std::vector<Elevation>{Elevation::kNeutral, Elevation::kSouthUp, Elevation::kNorthUp,
                                           Elevation::kSouthUp, Elevation::kNeutral}));
}

TEST(FieldTrajectory, RespectsSpeedLimitAndSampleRate) {
  const TrajectoryOptions options{0.5, 50.0};
  const std::vector<Motion> motions = {Rotate{1.3}, PivotWalk{-0.4, 3}, Wait{0.37},
                                       SetElevation{Elevation::kNorthUp}, Rotate{-2.0}};
  const FieldTrajectory t = expand(motions, {}, options);
  const auto& s = t.samples();
  for (std::size_t i = 0; i + 1 < s.size(); ++i) {
    const double dt = s[i + 1].time - s[i].time;
    const double da = std::abs(s[i + 1].field.azimuth - s[i].field.azimuth);
    EXPECT_GE(dt, 0.0);
    EXPECT_LE(dt, 1.0 / options.sample_rate + 1e-12);
    EXPECT_LE(da, options.max_angular_speed * dt * (1 + 1e-9) + 1e-15);
    EXPECT_LE(s[i].motion, s[i + 1].motion);
  }
  // Every sample on the grid of the sample period; each turn or hold rounded up to it (the
  // wait of 0.37 s takes 19 periods of 20 ms, the rest are whole already).
  for (const FieldSample& sample : s) {
    const double periods = std::round(sample.time * options.sample_rate);
    EXPECT_EQ(sample.time, periods / options.sample_rate);
  }
  const double expected = 1.3 / 0.5 + 3 * 2 * 0.4 / 0.5 + 0.38 + 2.0 / 0.5;
  EXPECT_NEAR(t.duration(), expected, 1e-9);
  EXPECT_EQ(t.periods(), 589);
  EXPECT_NEAR(s.back().field.azimuth, 1.3 - 2.0, 1e-12);
  EXPECT_EQ(s.back().field.elevation, Elevation::kNorthUp);
  EXPECT_EQ(s.back().motion, 4u);
  const FieldState end = final_field(motions, {});
  EXPECT_NEAR(end.azimuth, s.back().field.azimuth, 1e-12);
  EXPECT_EQ(end.elevation, Elevation::kNorthUp);
}

TEST(FieldTrajectory, MotionsExpandedOneByOneGiveTheSamePeriodsAsTogether) {
  // What makes a plan replay exactly however its motions are grouped or merged.
  const TrajectoryOptions options{kPi / 8, 60.0};
  const std::vector<Motion> motions = {Rotate{0.77}, PivotWalk{0.31, 1}, PivotWalk{0.31, 1}, Wait{0.123},
                                       Wait{0.4}, Rotate{-1.9}, PivotWalk{-0.6, 2}};
  const FieldTrajectory together = expand(motions, {0.2, Elevation::kNeutral}, options);
  std::vector<FieldState> one_by_one;
  FieldState field{0.2, Elevation::kNeutral};
  for (const Motion& m : motions) {
    const FieldTrajectory part = expand({m}, field, options);
    for (std::int64_t k = 0; k < part.periods(); ++k) one_by_one.push_back(part.during_period(k));
    field = part.samples().back().field;
  }
  ASSERT_EQ(static_cast<std::int64_t>(one_by_one.size()), together.periods());
  for (std::size_t k = 0; k < one_by_one.size(); ++k) {
    ASSERT_EQ(together.during_period(static_cast<std::int64_t>(k)), one_by_one[k]) << "period " << k;
  }
  EXPECT_EQ(together.samples().back().field, field);
  // Two one-cycle walks are the same periods as one two-cycle walk.
  const FieldTrajectory merged = expand({PivotWalk{0.31, 2}}, {0.2, Elevation::kNeutral}, options);
  const FieldTrajectory split = expand({PivotWalk{0.31, 1}, PivotWalk{0.31, 1}}, {0.2, Elevation::kNeutral}, options);
  ASSERT_EQ(merged.periods(), split.periods());
  for (std::int64_t k = 0; k < merged.periods(); ++k) EXPECT_EQ(merged.during_period(k), split.during_period(k));
}

TEST(FieldTrajectory, WholePeriodsCoverTheTimeAndForgiveRounding) {
  EXPECT_EQ(whole_periods(0.0, 60.0), 0);
  EXPECT_EQ(whole_periods(-1.0, 60.0), 0);
  EXPECT_EQ(whole_periods(1e-9, 60.0), 1);
  EXPECT_EQ(whole_periods(0.5, 60.0), 30);
  EXPECT_EQ(whole_periods(0.51, 60.0), 31);
  EXPECT_EQ(whole_periods(17 * (1.0 / 60.0), 60.0), 17);  // a settling wait of 17 steps
}

TEST(FieldTrajectory, InterpolatesBetweenSamples) {
  const FieldTrajectory t = expand({Rotate{1.0}}, {}, {1.0, 10.0});
  EXPECT_NEAR(t.at(0.55).azimuth, 0.55, 1e-12);
  EXPECT_NEAR(t.at(-1.0).azimuth, 0.0, 0.0);
  EXPECT_NEAR(t.at(5.0).azimuth, 1.0, 1e-12);
  EXPECT_THROW(expand({Rotate{1.0}}, {}, {0.0, 10.0}), std::invalid_argument);
}

}  // namespace
}  // namespace mmc
