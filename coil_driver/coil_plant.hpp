#pragma once
// One simulated coil and its amplifier, for the firmware emulator.
//
// The coil is a resistance R in series with an inductance L: L·di/dt = V − R·i. The amplifier
// regulates the current to its set-point with a feed-forward and a proportional term,
//     V = R·i_set + (L/τ_c)·(i_set − i),
// clamped to the supply ±V_s. Unclamped, the current follows the set-point as a first-order
// lag; clamped, it slews at (V_s − R·i)/L — the physical reason for the host's rate limit.

namespace mmc::coil {

struct CoilPlantParams {
  double resistance = 0.0;             // Ω, > 0
  double inductance = 0.0;             // H, > 0
  double supply_voltage = 0.0;         // V, > 0
  double control_time_constant = 1e-3; // s, of the amplifier's current loop
};

class CoilPlant {
 public:
  explicit CoilPlant(const CoilPlantParams& params) : params_(params) {}

  /// Advances by `dt` seconds with the set-point held.
  void advance(double setpoint, double dt);

  double current() const { return current_; }
  /// The amplifier voltage of the last sub-step.
  double voltage() const { return voltage_; }

 private:
  CoilPlantParams params_;
  double current_ = 0.0;
  double voltage_ = 0.0;
};

}  // namespace mmc::coil
