#pragma once
// The coil controller: field commands in, safe current set-points out. It is the one place
// where every safety rule of the coil system is applied, in this order, every step:
//
//   1. thermal estimate of each coil from the output it held since the last step;
//   2. watchdog: no accepted command for watchdog_timeout → latch fault::kWatchdog;
//      a coil at its trip temperature → latch fault::kOvertemp;
//   3. target: zero current while a fault is latched, while inhibited (no link, or the device
//      reports its own fault), after shut_down() or before the first command; otherwise the
//      commanded field, saturated into the limits with the coils' thermal derating
//      (current_limits.hpp: the field keeps its direction and only shrinks);
//   4. rate limit from the previous output toward the target (max_rate_k per second, never
//      covering more than max_step seconds in one step, however late the step comes);
//   5. a final guard: an output that breaks the hard current or power limit or the rate limit
//      — impossible by construction, counted if it happens — is replaced by the previous one.
//
// So an output never exceeds a current, power or rate limit, whatever the commands: invalid
// ones (non-finite, out of range) are refused and leave the target unchanged. Time is
// explicit (seconds on a monotonic clock); the controller has no clock and no I/O.

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>

#include "coil_driver/channels.hpp"
#include "coil_driver/current_limits.hpp"
#include "coil_driver/faults.hpp"
#include "coil_driver/field_command.hpp"
#include "coil_driver/field_model.hpp"
#include "coil_driver/thermal_model.hpp"
#include "coil_driver/watchdog.hpp"

namespace mmc::coil {

struct ControllerSettings {
  FieldCommandSettings command;
  EndpointLimits limits;                          // the hard limits
  Vec3 max_rate = Vec3::Zero();                   // A/s per channel, > 0
  std::array<ThermalParams, kChannels> thermal;   // per coil
  double watchdog_timeout = 0.0;                  // s, > 0
  double max_step = 0.0;                          // s, > 0
};

struct CoilOutput {
  Vec3 current = Vec3::Zero();      // A, the set-point
  Vec3 field = Vec3::Zero();        // T, the model's field at `current`
  double scale = 1.0;               // applied to the requested field (1: not saturated)
  std::uint32_t faults = 0;         // latched faults plus kDerated, kSaturated and kRejected
                                    // of this step
  Vec3 temperature = Vec3::Zero();  // °C, estimated
  Vec3 derating = Vec3::Ones();     // factor on each channel's current limit
  bool saturated() const;
};

class CoilController {
 public:
  CoilController(FieldModel model, ControllerSettings settings, double now);

  /// Takes a field command; it becomes the target and feeds the watchdog. A command is refused
  /// — the target stays as it was, the watchdog is not fed, kRejected is set — when it is
  /// invalid, a fault is latched or the controller is shutting down; the reason is returned.
  std::optional<std::string> command(const FieldCommand& command, double now);

  /// Advances to `now` and returns the new output (see the steps above).
  const CoilOutput& step(double now);

  /// Holds the target at zero without latching (no link; the device has latched a fault of
  /// its own and waits for a reset).
  void set_inhibited(bool inhibited) { inhibited_ = inhibited; }
  /// Latches faults from outside (fault::kLink on a lost link, device faults).
  void latch(std::uint32_t faults) { latched_ |= faults & fault::kLatching; }
  /// Clears the latched faults whose cause is gone (an overheated coil stays latched until it
  /// has cooled below its derate temperature) and forgets the target, so nothing resumes by
  /// itself. Returns true when no fault remains latched.
  bool reset();
  /// Ramps to zero for good; later commands are refused.
  void shut_down() { shutting_down_ = true; }
  bool shutting_down() const { return shutting_down_; }

  const CoilOutput& output() const { return output_; }
  std::uint32_t latched_faults() const { return latched_; }
  /// Outputs the final guard had to replace; zero unless the construction above is broken.
  std::size_t guard_interventions() const { return guard_interventions_; }
  const FieldModel& model() const { return model_; }
  const ControllerSettings& settings() const { return settings_; }

 private:
  // The target of step 3 and the output flags it implies.
  Vec3 target_current(const Vec3& derating);

  FieldModel model_;
  ControllerSettings settings_;
  std::array<ThermalModel, kChannels> thermal_;
  Watchdog watchdog_;
  double last_time_;
  std::optional<Vec3> target_field_;
  std::uint32_t latched_ = 0;
  bool inhibited_ = false;
  bool shutting_down_ = false;
  bool rejected_ = false;
  std::size_t guard_interventions_ = 0;
  CoilOutput output_;
};

}  // namespace mmc::coil
