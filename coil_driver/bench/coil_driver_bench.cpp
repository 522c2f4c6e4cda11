// coil_driver_bench: how fast the coil driver's hot paths run. Prints one line per figure.
//
//   build/coil_driver/coil_driver_bench
//
// The control loop runs at 100 Hz; these figures show how much of a 10 ms tick the driver's
// own work takes, and how fast the protocol decoder keeps up with a serial line.

#include <chrono>
#include <cstdio>
#include <random>
#include <vector>

#include "coil_driver/calibration_fit.hpp"
#include "coil_driver/coil_controller.hpp"
#include "coil_driver/field_model.hpp"
#include "coil_driver/protocol.hpp"

namespace {

using namespace mmc::coil;
using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

FieldModel bench_model() {
  Mat3 m;
  m << 9.0e-4, 2.0e-5, -1.5e-5, -1.0e-5, 8.8e-4, 2.5e-5, 3.0e-5, -2.0e-5, 1.1e-3;
  return FieldModel(m, Vec3(1.0e-5, 2.0e-5, -4.5e-5));
}

ControllerSettings bench_settings() {
  ControllerSettings s;
  s.command = {0.006, 0.3};
  s.limits = {Vec3(5.0, 5.0, 4.0), Vec3(1.5, 1.5, 1.2), 60.0};
  s.max_rate = Vec3(400.0, 400.0, 300.0);
  s.thermal.fill(ThermalParams{25.0, 600.0, 1.0, 60.0, 80.0});
  s.watchdog_timeout = 0.5;
  s.max_step = 0.02;
  return s;
}

void bench_controller() {
  CoilController controller(bench_model(), bench_settings(), 0.0);
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> azimuth(-3.0, 3.0);
  std::uniform_real_distribution<double> magnitude(0.0, 0.006);
  constexpr int kSteps = 1'000'000;
  double now = 0.0;
  double checksum = 0.0;
  const auto start = Clock::now();
  for (int i = 0; i < kSteps; ++i) {
    controller.command({azimuth(rng), ElevationMode::kSouthUp, 0.0, magnitude(rng)}, now);
    checksum += controller.step(now += 0.01).current.sum();
  }
  const double t = seconds_since(start);
  std::printf("controller: %d command+step pairs in %.3f s: %.0f ns per step (%.5f%% of a 10 ms tick), checksum %.3f\n",
              kSteps, t, t / kSteps * 1e9, t / kSteps / 0.01 * 100.0, checksum);
}

void bench_protocol() {
  std::vector<std::uint8_t> stream;
  constexpr int kFrames = 200'000;
  for (int i = 0; i < kFrames; ++i) {
    protocol::Telemetry t;
    t.current_ua = {i, -i, 2 * i};
    t.temperature_mc = {25000 + i % 1000, 26000, 27000};
    t.last_seq = static_cast<std::uint32_t>(i);
    const auto frame = protocol::encode({static_cast<std::uint32_t>(i), t});
    stream.insert(stream.end(), frame.begin(), frame.end());
  }
  const auto start = Clock::now();
  protocol::FrameDecoder decoder;
  std::vector<protocol::Packet> packets;
  packets.reserve(kFrames);
  decoder.feed(stream, packets);
  const double t = seconds_since(start);
  std::printf("decoder: %zu telemetry frames (%zu bytes) in %.3f s: %.1f MB/s, %.0f frames/s "
              "(a 115200 baud line carries ~11.5 kB/s)\n",
              packets.size(), stream.size(), t, stream.size() / t / 1e6, packets.size() / t);
}

void bench_calibration() {
  const FieldModel truth = bench_model();
  std::mt19937_64 rng(2);
  std::uniform_real_distribution<double> amps(-5.0, 5.0);
  std::normal_distribution<double> noise(0.0, 1e-6);
  std::vector<CalibrationSample> samples;
  for (int i = 0; i < 100'000; ++i) {
    const Vec3 current(amps(rng), amps(rng), amps(rng));
    samples.push_back({current, truth.field(current) + Vec3(noise(rng), noise(rng), noise(rng))});
  }
  const auto start = Clock::now();
  const CalibrationFit fit = fit_calibration(samples);
  const double t = seconds_since(start);
  std::printf("calibration fit: %zu samples in %.3f s, largest error in M %.3g T/A\n", samples.size(), t,
              (fit.actuation - truth.actuation()).cwiseAbs().maxCoeff());
}

}  // namespace

int main() {
  bench_controller();
  bench_protocol();
  bench_calibration();
  return 0;
}
