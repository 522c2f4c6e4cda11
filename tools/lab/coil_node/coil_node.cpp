#include "tools/lab/coil_node/coil_node.hpp"

#include <chrono>
#include <cmath>
#include <exception>
#include <limits>
#include <memory>

#include <lcm/lcm-cpp.hpp>
#include <mmc/coil_reset_t.hpp>
#include <mmc/coil_status_t.hpp>
#include <mmc/heartbeat_t.hpp>

#include "coil_driver/coil_backend.hpp"
#include "coil_driver/coil_controller.hpp"
#include "coil_driver/faults.hpp"
#include "core/error.hpp"
#include "tools/lab/coil_node/coil_messages.hpp"
#include "tools/lab/lcm_bridge/printable.hpp"
#include "tools/lab/lcm_bridge/subscription.hpp"
#include "tools/lab/node/node_bus.hpp"
#include "tools/lab/node/node_loop.hpp"

namespace mmc::coil_node {
namespace {

double monotonic_seconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

// The node's state between callbacks; everything runs on the loop's thread.
class CoilDriverNode {
 public:
  CoilDriverNode(const coil::CoilDriverConfig& config, lcm::LCM& lcm, std::ostream& log,
                 lcm_bridge::Rejections& rejections)
      : config_(config),
        lcm_(lcm),
        log_(log),
        rejections_(rejections),
        controller_(config.model, config.controller, monotonic_seconds()),
        backend_(coil::make_backend(config, monotonic_seconds())) {}

  void on_field_command(const field_cmd_t& message) {
    auto command = field_command_from_lcm(message);
    std::optional<std::string> refusal;
    if (auto* why = std::get_if<std::string>(&command)) {
      refusal = *why;
    } else {
      refusal = controller_.command(std::get<coil::FieldCommand>(command), monotonic_seconds());
    }
    if (!refusal) {
      field_cmd_seq_ = message.seq;
      field_cmd_lab_time_ = std::isfinite(message.lab_time) ? message.lab_time : 0.0;
      refusal_.clear();
      return;
    }
    refusal_ = *refusal;
    rejections_.add("MMC_FIELD_CMD", "field command refused: " + refusal_);  // counted, logged per reason
  }

  void on_reset(const coil_reset_t& message) {
    const bool clear = controller_.reset();
    backend_->reset_faults();
    refusal_.clear();
    log_ << "coil-driver: reset by " << (message.requested_by.empty() ? "?" : lcm_bridge::printable(message.requested_by))
         << (clear ? ": faults cleared" : ": coils still hot, overtemp stays latched") << std::endl;
  }

  void tick() {
    const double now = monotonic_seconds();
    const coil::CoilOutput& out = controller_.step(now);
    reading_ = backend_->exchange(out.current, now);
    if (reading_.lost) {
      controller_.latch(coil::fault::kLink);
      log_ << "coil-driver: link lost: " << reading_.problem << std::endl;
    }
    if (reading_.link_ok != link_was_ok_) {
      if (reading_.link_ok) log_ << "coil-driver: " << backend_->name() << " link up" << std::endl;
      link_was_ok_ = reading_.link_ok;
      ever_connected_ = ever_connected_ || reading_.link_ok;
    }
    controller_.set_inhibited(!reading_.link_ok || (reading_.device_faults & coil::fault::kLatching) != 0);
    if (out.faults != faults_logged_) {
      log_ << "coil-driver: faults " << coil::fault::describe(out.faults) << std::endl;
      faults_logged_ = out.faults;
    }
    const coil_cmd_t setpoints = to_lcm(out, field_cmd_seq_, field_cmd_lab_time_, {node::now_utime(), cmd_seq_.next()});
    lcm_.publish("MMC_COIL_CMD", &setpoints);
  }

  /// The heartbeat's view: an error while a fault is latched, a warning without a link.
  void report_health(node::NodeLoop& loop) const {
    const std::uint32_t latched = controller_.latched_faults() | (reading_.device_faults & coil::fault::kLatching);
    if (latched != 0) {
      loop.set_status(heartbeat_t::STATUS_ERROR, "latched: " + coil::fault::describe(latched));
    } else if (!reading_.link_ok) {
      loop.set_status(heartbeat_t::STATUS_WARN, reading_.problem);
    } else {
      loop.set_status(heartbeat_t::STATUS_OK, "");
    }
  }

  void publish_status() {
    const coil::CoilOutput& out = controller_.output();
    coil_status_t s;
    s.utime = node::now_utime();
    s.seq = status_seq_.next();
    s.backend = std::string(backend_->name());
    s.link_ok = reading_.link_ok;
    for (int k = 0; k < coil::kChannels; ++k) {
      s.current[k] = reading_.current ? (*reading_.current)(k) : std::numeric_limits<double>::quiet_NaN();
      s.temperature[k] = reading_.temperature ? (*reading_.temperature)(k) : out.temperature(k);
      s.setpoint[k] = out.current(k);
      s.temperature_estimate[k] = out.temperature(k);
    }
    s.faults = static_cast<std::int32_t>(out.faults | (reading_.link_ok ? 0 : coil::fault::kLink));
    s.last_seq_seen = reading_.last_seq_seen;
    s.device_faults = static_cast<std::int32_t>(reading_.device_faults);
    s.commands_rejected = static_cast<std::int64_t>(rejections_.total());
    s.message = reading_.link_ok ? refusal_ : reading_.problem;
    lcm_.publish("MMC_COIL_STATUS", &s);
  }

  void shut_down() {
    controller_.shut_down();
    shutdown_deadline_ = monotonic_seconds() + config_.shutdown_timeout;
    log_ << "coil-driver: stopping: ramping the coils to zero" << std::endl;
  }

  /// During shut-down: the set-point is zero and the device confirms it (or never had a link
  /// in this run, so never got a set-point from us).
  bool at_zero() const {
    if (!controller_.output().current.isZero(0.0)) return false;
    if (!ever_connected_) return true;
    return reading_.current && reading_.current->cwiseAbs().maxCoeff() <= config_.zero_current_tolerance;
  }
  bool shutdown_overdue() const { return monotonic_seconds() > shutdown_deadline_; }

 private:
  const coil::CoilDriverConfig& config_;
  lcm::LCM& lcm_;
  std::ostream& log_;
  lcm_bridge::Rejections& rejections_;  // every refused message, from the bus or the controller
  coil::CoilController controller_;
  std::unique_ptr<coil::CoilBackend> backend_;
  coil::BackendReading reading_;
  node::Sequence cmd_seq_;
  node::Sequence status_seq_;
  std::int64_t field_cmd_seq_ = -1;
  double field_cmd_lab_time_ = 0.0;
  std::string refusal_;  // why the latest field command was refused (empty: accepted)
  bool link_was_ok_ = false;
  bool ever_connected_ = false;
  std::uint32_t faults_logged_ = 0;
  double shutdown_deadline_ = 0.0;
};

}  // namespace

int run_coil_node(const coil::CoilDriverConfig& config, const std::string& lcm_url, std::ostream& log,
                  std::optional<lcm_bridge::AuthKey> key) {
  node::NodeBus bus("coil-driver", lcm_url);
  lcm::LCM& lcm = bus.lcm();
  lcm_bridge::Rejections rejections(log, "coil-driver");
  CoilDriverNode driver(config, lcm, log, rejections);
  node::NodeLoop loop(lcm, bus.stop(), "coil-driver");
  std::optional<lcm_bridge::MessageVerifier> command_verifier, reset_verifier;
  if (key) {
    command_verifier.emplace(*key);
    reset_verifier.emplace(*key);
  } else {
    log << "coil-driver: no --auth-key: field commands and resets are NOT authenticated" << std::endl;
  }
  lcm_bridge::Subscription<field_cmd_t> commands(
      lcm, "MMC_FIELD_CMD",
      lcm_bridge::authenticated<field_cmd_t>(command_verifier, [&](const field_cmd_t& m) { driver.on_field_command(m); }),
      &rejections);
  lcm_bridge::Subscription<coil_reset_t> resets(
      lcm, "MMC_COIL_RESET",
      lcm_bridge::authenticated<coil_reset_t>(reset_verifier, [&](const coil_reset_t& m) { driver.on_reset(m); }),
      &rejections);
  bool stopping = false;
  bool confirmed = false;
  loop.every(config.tick_period, [&] {
    driver.tick();
    driver.report_health(loop);
    if (!stopping) return;
    confirmed = driver.at_zero();
    if (confirmed || driver.shutdown_overdue()) loop.request_stop();
  });
  loop.every(config.status_period, [&] { driver.publish_status(); });

  // Whatever ends the run — a signal, or an error of the device or the node — the coils ramp
  // down before the process exits.
  std::exception_ptr failure;
  try {
    const int signal = loop.run();
    log << "coil-driver: signal " << signal << std::endl;
  } catch (const std::exception& e) {
    log << "coil-driver: error: " << e.what() << std::endl;
    failure = std::current_exception();
  }
  stopping = true;
  driver.shut_down();
  for (;;) {
    try {
      if (loop.run() == 0) break;
      log << "coil-driver: signal ignored: still ramping down" << std::endl;
    } catch (const std::exception& e) {
      log << "coil-driver: error while ramping down: " << e.what() << "; set-points stay at zero" << std::endl;
      break;
    }
  }
  driver.publish_status();
  if (!confirmed) {
    log << "coil-driver: the device did not confirm zero current within " << config.shutdown_timeout
        << " s; set-points are zero and the device's watchdog will stop the coils" << std::endl;
    return 1;
  }
  log << "coil-driver: coils at zero, exiting" << std::endl;
  if (failure) std::rethrow_exception(failure);
  return 0;
}

}  // namespace mmc::coil_node
