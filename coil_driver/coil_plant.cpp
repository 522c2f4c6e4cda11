#include "coil_driver/coil_plant.hpp"

#include <algorithm>
#include <cmath>

namespace mmc::coil {
namespace {

constexpr double kSubStep = 1e-4;        // s
constexpr int kMaxSubSteps = 10000;      // a long pause is simulated in coarser (still exact) steps

}  // namespace

void CoilPlant::advance(double setpoint, double dt) {
  if (!(dt > 0.0)) return;
  const double R = params_.resistance;
  const double L = params_.inductance;
  const int n = std::clamp(static_cast<int>(std::ceil(dt / kSubStep)), 1, kMaxSubSteps);
  const double h = dt / n;
  for (int i = 0; i < n; ++i) {
    const double wanted = R * setpoint + (L / params_.control_time_constant) * (setpoint - current_);
    voltage_ = std::clamp(wanted, -params_.supply_voltage, params_.supply_voltage);
    if (voltage_ == wanted) {
      // Linear regulation: di/dt = (i_set − i)·(R/L + 1/τ_c), solved exactly over the sub-step.
      const double rate = R / L + 1.0 / params_.control_time_constant;
      current_ = setpoint + (current_ - setpoint) * std::exp(-rate * h);
    } else {
      // Saturated at the supply: the R–L response to a constant voltage.
      const double final_current = voltage_ / R;
      current_ = final_current + (current_ - final_current) * std::exp(-R / L * h);
    }
  }
}

}  // namespace mmc::coil
