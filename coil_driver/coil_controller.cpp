#include "coil_driver/coil_controller.hpp"

#include <algorithm>
#include <cmath>

namespace mmc::coil {
namespace {

std::array<ThermalModel, kChannels> thermal_models(const std::array<ThermalParams, kChannels>& p) {
  return {ThermalModel(p[0]), ThermalModel(p[1]), ThermalModel(p[2])};
}

bool within_rate(const Vec3& previous, const Vec3& next, const Vec3& max_rate, double dt) {
  for (int k = 0; k < kChannels; ++k) {
    if (std::abs(next(k) - previous(k)) > max_rate(k) * dt) return false;
  }
  return true;
}

}  // namespace

bool CoilOutput::saturated() const { return (faults & fault::kSaturated) != 0; }

CoilController::CoilController(FieldModel model, ControllerSettings settings, double now)
    : model_(std::move(model)),
      settings_(std::move(settings)),
      thermal_(thermal_models(settings_.thermal)),
      watchdog_(settings_.watchdog_timeout),
      last_time_(now) {
  output_.field = model_.field(output_.current);
  for (int k = 0; k < kChannels; ++k) output_.temperature(k) = thermal_[k].temperature();
}

std::optional<std::string> CoilController::command(const FieldCommand& command, double now) {
  std::optional<std::string> refusal = field_command_problem(command, settings_.command);
  if (!refusal && shutting_down_) refusal = "the coil driver is shutting down";
  if (!refusal && latched_ != 0) {
    refusal = "fault latched (" + fault::describe(latched_) + "): reset required";
  }
  rejected_ = refusal.has_value();
  if (refusal) return refusal;
  target_field_ = field_vector(command, settings_.command);
  watchdog_.feed(now);
  return std::nullopt;
}

bool CoilController::reset() {
  bool cooled = true;
  for (const ThermalModel& t : thermal_) cooled = cooled && t.cooled();
  latched_ = cooled ? 0 : fault::kOvertemp;
  watchdog_.reset();
  target_field_.reset();
  rejected_ = false;
  return latched_ == 0;
}

Vec3 CoilController::target_current(const Vec3& derating) {
  if (latched_ != 0 || inhibited_ || shutting_down_ || !target_field_) return Vec3::Zero();
  const EndpointLimits derated{settings_.limits.max_current.cwiseProduct(derating),
                               settings_.limits.resistance, settings_.limits.max_power};
  // I(s) = M⁻¹(s·b − b₀): every point of this line makes a field along b.
  const CurrentLine line{model_.currents(Vec3::Zero()), model_.currents_for_change(*target_field_)};
  const Saturation saturation = saturate(line, derated);
  output_.scale = saturation.scale;
  if (saturation.saturated()) output_.faults |= fault::kSaturated;
  return saturation.current;
}

const CoilOutput& CoilController::step(double now) {
  const double elapsed = std::max(0.0, now - last_time_);
  last_time_ = std::max(last_time_, now);
  const Vec3 previous = output_.current;
  Vec3 derating;
  for (int k = 0; k < kChannels; ++k) {
    thermal_[k].advance(previous(k), settings_.limits.resistance(k), elapsed);
    if (thermal_[k].tripped()) latched_ |= fault::kOvertemp;
    derating(k) = thermal_[k].derating();
  }
  if (watchdog_.check(now)) latched_ |= fault::kWatchdog;

  output_.faults = 0;
  output_.scale = 1.0;
  const Vec3 target = target_current(derating);
  const double dt = std::min(elapsed, settings_.max_step);
  Vec3 next = rate_limit(previous, target, settings_.max_rate, dt);
  if (!within_limits(next, settings_.limits) || !within_rate(previous, next, settings_.max_rate, dt)) {
    next = previous;
    ++guard_interventions_;
  }

  output_.current = next;
  output_.field = model_.field(next);
  output_.faults |= latched_;
  if (derating.minCoeff() < 1.0) output_.faults |= fault::kDerated;
  if (rejected_) output_.faults |= fault::kRejected;
  for (int k = 0; k < kChannels; ++k) output_.temperature(k) = thermal_[k].temperature();
  output_.derating = derating;
  return output_;
}

}  // namespace mmc::coil
