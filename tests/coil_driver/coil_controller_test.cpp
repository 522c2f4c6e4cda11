// The coil controller: the safety property over random command sequences, tracking, the
// watchdog, thermal derating and trip.

#include <cmath>
#include <limits>
#include <random>

#include <gtest/gtest.h>

#include "coil_driver/coil_controller.hpp"
#include "coil_driver/faults.hpp"
#include "core/geometry.hpp"
#include "tests/coil_driver/coil_fixtures.hpp"

namespace mmc::coil {
namespace {

using testing::angle_between;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

FieldCommand neutral(double azimuth, double magnitude) {
  return {azimuth, ElevationMode::kNeutral, 0.0, magnitude};
}

// A command from the whole space of what a sender might say, sane or not.
FieldCommand random_command(std::mt19937_64& rng) {
  std::uniform_int_distribution<int> kind(0, 9);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  FieldCommand c;
  c.azimuth = (unit(rng) - 0.5) * 20.0;
  c.elevation = static_cast<ElevationMode>(kind(rng) % 4);
  c.elevation_angle = (unit(rng) - 0.5) * 3.2;  // sometimes beyond ±π/2
  c.magnitude = unit(rng) * 0.006;              // up to the maximum: saturates often
  switch (kind(rng)) {
    case 0: c.magnitude = kNaN; break;
    case 1: c.azimuth = unit(rng) < 0.5 ? kInf : -kInf; break;
    case 2: c.magnitude = 1e300; break;
    case 3: c.elevation_angle = kNaN; break;
    case 4: c.magnitude = -c.magnitude; break;
    default: break;
  }
  return c;
}

// Commands `c` and steps, `steps` times 10 ms (commands keep the watchdog fed).
double hold(CoilController& controller, const FieldCommand& c, double now, int steps) {
  for (int i = 0; i < steps; ++i) {
    controller.command(c, now);
    controller.step(now += 0.01);
  }
  return now;
}

struct Exercised {
  int steps = 0;
  int saturated = 0;
  int derated = 0;
  int watchdog = 0;
  int overtemp = 0;
  int rate_bound = 0;  // steps on which some channel moved at its full rate
};

TEST(CoilController, NoOutputEverBreaksACurrentPowerOrRateLimit) {
  std::mt19937_64 rng(20240606);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  Exercised seen;
  for (int sequence = 0; sequence < 1000; ++sequence) {
    ControllerSettings settings = testing::lab_settings();
    // Some sequences with coils that heat within seconds, so derating and trips happen too.
    if (sequence % 3 == 0) {
      for (ThermalParams& t : settings.thermal) t = {25.0, 0.5 + 2.0 * unit(rng), 2.0 + 40.0 * unit(rng), 60.0, 80.0};
    }
    const ControllerSettings limits = settings;
    CoilController controller(testing::coupled_model(), settings, 0.0);
    double now = 0.0;
    Vec3 previous = Vec3::Zero();
    FieldCommand last = neutral(0.0, 0.003);
    for (int i = 0; i < 400; ++i) {
      const double r = unit(rng);
      if (r < 0.5) {
        last = random_command(rng);
        controller.command(last, now);
      } else if (r < 0.6) {
        last.azimuth += kPi;  // a reversal of a command that was (perhaps) valid
        controller.command(last, now);
      } else if (r < 0.64) {
        controller.reset();
      } else if (r < 0.65) {
        controller.set_inhibited(unit(rng) < 0.5);
      }
      // Usually a regular tick; sometimes a burst, a stall, or a long silence (watchdog).
      const double u = unit(rng);
      const double dt = u < 0.05 ? 0.0 : u < 0.1 ? 1e-4 : u < 0.98 ? 0.001 + 0.02 * unit(rng) : 0.3 + unit(rng);
      now += dt;
      const CoilOutput& out = controller.step(now);
      const double covered = std::min(dt, limits.max_step);
      ASSERT_TRUE(out.current.allFinite());
      for (int k = 0; k < kChannels; ++k) {
        ASSERT_LE(std::abs(out.current(k)), limits.limits.max_current(k)) << "sequence " << sequence << " step " << i;
        ASSERT_LE(std::abs(out.current(k) - previous(k)), limits.max_rate(k) * covered)
            << "sequence " << sequence << " step " << i << " dt " << dt;
        if (std::abs(out.current(k) - previous(k)) > 0.99 * limits.max_rate(k) * covered && covered > 0) {
          ++seen.rate_bound;
        }
      }
      ASSERT_LE(coil_power(out.current, limits.limits.resistance), limits.limits.max_power)
          << "sequence " << sequence << " step " << i;
      previous = out.current;
      ++seen.steps;
      seen.saturated += (out.faults & fault::kSaturated) != 0;
      seen.derated += (out.faults & fault::kDerated) != 0;
      seen.watchdog += (out.faults & fault::kWatchdog) != 0;
      seen.overtemp += (out.faults & fault::kOvertemp) != 0;
    }
    EXPECT_EQ(controller.guard_interventions(), 0u) << "sequence " << sequence;
  }
  // The random sequences reached every limit and fault, so the bounds above were tested.
  EXPECT_GT(seen.saturated, seen.steps / 50);
  EXPECT_GT(seen.derated, 100);
  EXPECT_GT(seen.watchdog, 100);
  EXPECT_GT(seen.overtemp, 10);
  EXPECT_GT(seen.rate_bound, 1000);
}

TEST(CoilController, ReachesTheCommandedFieldAndReportsIt) {
  const FieldModel model = testing::coupled_model();
  CoilController controller(model, testing::lab_settings(), 0.0);
  FieldCommand c = neutral(0.4, 0.003);
  c.elevation = ElevationMode::kSouthUp;
  ASSERT_FALSE(controller.command(c, 0.0));
  hold(controller, c, 0.0, 100);
  const CoilOutput& out = controller.output();
  const Vec3 wanted = field_vector(c, controller.settings().command);
  EXPECT_LT((out.field - wanted).norm(), 1e-15);
  EXPECT_EQ(out.current, model.currents(wanted));
  EXPECT_LT(out.field.z(), 0.0);  // south-up
  EXPECT_EQ(out.scale, 1.0);
  EXPECT_EQ(out.faults, 0u);
}

TEST(CoilController, SaturatedCommandIsScaledAlongItsDirectionAndFlagged) {
  const FieldModel model = testing::coupled_model();
  CoilController controller(model, testing::lab_settings(), 0.0);
  const FieldCommand c = neutral(-2.0, 0.006);  // ~6.7 A on y: beyond 5 A, and beyond 60 W
  hold(controller, c, 0.0, 100);
  const CoilOutput& out = controller.output();
  EXPECT_TRUE(out.saturated());
  EXPECT_LT(out.scale, 1.0);
  EXPECT_GT(out.scale, 0.5);
  EXPECT_LT(angle_between(out.field, field_vector(c, controller.settings().command)), 1e-12);
  EXPECT_NEAR(out.field.norm(), out.scale * 0.006, 1e-15);
}

TEST(CoilController, RefusedCommandKeepsTheTargetAndIsFlagged) {
  CoilController controller(testing::coupled_model(), testing::lab_settings(), 0.0);
  double now = hold(controller, neutral(0.0, 0.002), 0.0, 50);
  const Vec3 before = controller.output().current;
  const auto why = controller.command(neutral(0.0, kNaN), now);
  ASSERT_TRUE(why);
  EXPECT_NE(why->find("magnitude"), std::string::npos);
  controller.step(now += 0.01);
  EXPECT_EQ(controller.output().current, before);
  EXPECT_TRUE(controller.output().faults & fault::kRejected);
  controller.command(neutral(0.0, 0.002), now);
  EXPECT_FALSE(controller.step(now += 0.01).faults & fault::kRejected);
}

TEST(CoilController, WatchdogRampsDownAtTheRateLimitAndLatches) {
  ControllerSettings settings = testing::lab_settings();
  settings.max_rate = Vec3(40.0, 40.0, 40.0);  // slow enough to watch the ramp
  settings.watchdog_timeout = 0.505;          // not a multiple of the 10 ms step
  const FieldModel model = testing::diagonal_model();
  CoilController controller(model, settings, 0.0);
  double now = 0.0;
  double last_command = 0.0;
  for (int i = 0; i < 20; ++i) {
    controller.command(neutral(kPi / 2.0, 0.004), last_command = now);  // −x: −4 A on x
    controller.step(now += 0.01);
  }
  ASSERT_NEAR(controller.output().current.x(), -4.0, 1e-12);
  // Commands stop. Until the timeout nothing changes; then the current falls by the rate
  // limit every step (0.4 A per 10 ms) down to exactly zero.
  while (now + 0.01 < last_command + settings.watchdog_timeout) {
    EXPECT_NEAR(controller.step(now += 0.01).current.x(), -4.0, 1e-12);
  }
  EXPECT_EQ(controller.output().faults, 0u);
  std::vector<double> ramp;
  while (ramp.size() < 20) ramp.push_back(controller.step(now += 0.01).current.x());
  EXPECT_TRUE(controller.output().faults & fault::kWatchdog);
  EXPECT_NEAR(ramp[0], -3.6, 1e-6);
  for (std::size_t i = 1; i < ramp.size(); ++i) {
    if (ramp[i - 1] == 0.0) {
      EXPECT_EQ(ramp[i], 0.0);
    } else {
      EXPECT_NEAR(ramp[i] - ramp[i - 1], std::min(0.4, -ramp[i - 1]), 1e-6) << i;
    }
  }
  EXPECT_EQ(ramp.back(), 0.0);
  // Latched: a fresh command is refused and nothing moves.
  EXPECT_TRUE(controller.command(neutral(0.0, 0.001), now));
  EXPECT_EQ(controller.step(now += 0.01).current, Vec3::Zero());
  // An explicit reset clears the fault; the old target does not come back by itself.
  EXPECT_TRUE(controller.reset());
  for (int i = 0; i < 10; ++i) EXPECT_EQ(controller.step(now += 0.01).current, Vec3::Zero());
  EXPECT_EQ(controller.output().faults, 0u);
  ASSERT_FALSE(controller.command(neutral(0.0, 0.001), now));
  EXPECT_NEAR(controller.step(now += 0.01).current.y(), 0.4, 1e-6);
}

TEST(CoilController, NoWatchdogBeforeTheFirstCommand) {
  CoilController controller(testing::coupled_model(), testing::lab_settings(), 0.0);
  EXPECT_EQ(controller.step(100.0).faults, 0u);
  EXPECT_EQ(controller.output().current, Vec3::Zero());
}

// A controller on the diagonal model (1 mT/A) whose x coil heats as `thermal` says, with the
// power limit out of the way so only the thermal limits act.
CoilController with_x_coil(const ThermalParams& thermal) {
  ControllerSettings settings = testing::lab_settings();
  settings.limits.max_power = 1000.0;
  settings.thermal[0] = thermal;
  return CoilController(testing::diagonal_model(), settings, 0.0);
}

TEST(CoilController, ThermalDeratingSettlesBetweenDerateAndTrip) {
  // A 1.5 ohm coil at 2 K/W from 25 °C: at 5 A it would reach 100 °C. Derating from 60 °C to
  // 0 at 80 °C balances where 25 + 3·(5·(80 − T)/20)² = T: T = 65.33 °C, I = 3.667 A.
  CoilController controller = with_x_coil({25.0, 1.0, 2.0, 60.0, 80.0});
  double now = 0.0;
  int derated_steps = 0;
  for (int i = 0; i < 3000; ++i) {
    controller.command(neutral(-kPi / 2.0, 0.006), now);  // +x, 6 A asked, 5 A allowed
    derated_steps += (controller.step(now += 0.01).faults & fault::kDerated) != 0;
  }
  const CoilOutput& out = controller.output();
  EXPECT_NEAR(out.temperature.x(), 65.333, 0.01);
  EXPECT_NEAR(out.current.x(), 3.6667, 0.001);
  EXPECT_NEAR(out.derating.x(), 0.7333, 0.001);
  EXPECT_TRUE(out.faults & fault::kDerated);
  EXPECT_FALSE(out.faults & fault::kOvertemp);
  EXPECT_GT(derated_steps, 2500);
  EXPECT_NEAR(out.current.y(), 0.0, 1e-12);  // the direction stays +x
}

TEST(CoilController, HeatingFasterThanDeratingTripsAndLatchesUntilCool) {
  // 1000 K/W: one 10 ms step at full current heats the coil by tens of kelvin, faster than
  // derating can follow: the trip is the backstop.
  CoilController controller = with_x_coil({25.0, 10.0, 1000.0, 60.0, 80.0});
  double now = 0.0;
  bool tripped = false;
  for (int i = 0; i < 20 && !tripped; ++i) {
    controller.command(neutral(-kPi / 2.0, 0.005), now);
    tripped = controller.step(now += 0.01).faults & fault::kOvertemp;
  }
  ASSERT_TRUE(tripped);
  EXPECT_GE(controller.output().temperature.x(), 80.0);
  for (int i = 0; i < 10; ++i) controller.step(now += 0.01);
  EXPECT_EQ(controller.output().current, Vec3::Zero());
  // Still hot: a reset keeps the trip.
  EXPECT_FALSE(controller.reset());
  EXPECT_TRUE(controller.step(now += 0.01).faults & fault::kOvertemp);
  // Cooled below the derate temperature (τ = 10 s): the reset clears it.
  while (controller.output().temperature.x() >= 60.0) controller.step(now += 0.5);
  EXPECT_TRUE(controller.reset());
  EXPECT_EQ(controller.step(now += 0.01).faults, 0u);
}

TEST(CoilController, ShutDownRampsToZeroAndRefusesCommands) {
  CoilController controller(testing::coupled_model(), testing::lab_settings(), 0.0);
  double now = hold(controller, neutral(1.0, 0.004), 0.0, 50);
  ASSERT_GT(controller.output().current.norm(), 1.0);
  controller.shut_down();
  EXPECT_TRUE(controller.command(neutral(1.0, 0.004), now));
  for (int i = 0; i < 50; ++i) controller.step(now += 0.01);
  EXPECT_EQ(controller.output().current, Vec3::Zero());
}

TEST(CoilController, InhibitedHoldsZeroWithoutLatching) {
  CoilController controller(testing::coupled_model(), testing::lab_settings(), 0.0);
  controller.set_inhibited(true);
  controller.command(neutral(1.0, 0.002), 0.0);
  double now = 0.0;
  for (int i = 0; i < 10; ++i) EXPECT_EQ(controller.step(now += 0.01).current, Vec3::Zero());
  controller.set_inhibited(false);
  hold(controller, neutral(1.0, 0.002), now, 50);
  EXPECT_GT(controller.output().current.norm(), 1.0);
  EXPECT_EQ(controller.output().faults, 0u);
}

TEST(Watchdog, ArmsOnFirstFeedLatchesAndResetDisarms) {
  Watchdog w(0.5);
  EXPECT_FALSE(w.check(10.0));
  w.feed(10.0);
  EXPECT_FALSE(w.check(10.5));
  EXPECT_TRUE(w.check(10.5001));
  w.feed(10.6);
  EXPECT_TRUE(w.check(10.6));
  w.reset();
  EXPECT_FALSE(w.check(100.0));
}

}  // namespace
}  // namespace mmc::coil
