#include "coil_driver/thermal_model.hpp"

#include <algorithm>
#include <cmath>

namespace mmc::coil {

ThermalModel::ThermalModel(const ThermalParams& params)
    : params_(params), temperature_(params.ambient) {}

void ThermalModel::advance(double current, double resistance, double dt) {
  if (!(dt > 0.0)) return;
  const double steady = params_.ambient + params_.thermal_resistance * resistance * current * current;
  temperature_ = steady + (temperature_ - steady) * std::exp(-dt / params_.time_constant);
}

double ThermalModel::derating() const {
  const double span = params_.trip_temperature - params_.derate_temperature;
  return std::clamp((params_.trip_temperature - temperature_) / span, 0.0, 1.0);
}

}  // namespace mmc::coil
