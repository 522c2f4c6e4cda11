#pragma once
// A per-coil temperature estimate: I²R heating into a first-order thermal lag,
//     τ·dT/dt = T_ambient + R_th·R·I² − T,
// integrated exactly for a current held constant over each step. Above the derate temperature
// the coil's current limit shrinks linearly, reaching zero at the trip temperature; reaching
// the trip temperature is a fault (the controller latches it). A tripped coil may be reset
// once it has cooled below the derate temperature.

namespace mmc::coil {

struct ThermalParams {
  double ambient = 0.0;             // °C
  double time_constant = 0.0;       // s, > 0
  double thermal_resistance = 0.0;  // K/W: steady-state rise per watt dissipated, > 0
  double derate_temperature = 0.0;  // °C, above ambient
  double trip_temperature = 0.0;    // °C, above the derate temperature
};

class ThermalModel {
 public:
  /// Starts at ambient temperature.
  explicit ThermalModel(const ThermalParams& params);

  /// Advances by `dt` seconds with `current` (A) through a coil of `resistance` (Ω).
  void advance(double current, double resistance, double dt);

  double temperature() const { return temperature_; }
  /// The factor on the coil's current limit: 1 up to the derate temperature, falling linearly
  /// to 0 at the trip temperature.
  double derating() const;
  bool tripped() const { return temperature_ >= params_.trip_temperature; }
  /// Cool enough to clear a trip.
  bool cooled() const { return temperature_ < params_.derate_temperature; }

 private:
  ThermalParams params_;
  double temperature_;
};

}  // namespace mmc::coil
