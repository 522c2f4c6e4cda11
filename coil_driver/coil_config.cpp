#include "coil_driver/coil_config.hpp"

#include <string>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "coil_driver/calibration_file.hpp"
#include "coil_driver/serial_port.hpp"
#include "core/file_format.hpp"
#include "core/geometry.hpp"
#include "core/json_reader.hpp"

namespace mmc::coil {
namespace {

// Every setting has a physical range (docs/formats.md, "Coil files"): a typo must not switch a
// safety off, such as a watchdog of 1e308 s or a power limit no supply can reach.
constexpr double kMaxWatchdog = 5.0;   // s: longer, and the coils run on unattended

struct CoilSpec {
  EmulatedChannel channel;
  double max_rate = 0.0;
};

FieldModel read_field_model(const JsonReader& j, const std::filesystem::path& config_path) {
  if (j.has("calibration")) {
    j.expect_keys({"calibration"});
    std::filesystem::path file = j.at("calibration").string();
    if (file.is_relative()) file = config_path.parent_path() / file;
    return read_calibration_file(file);
  }
  if (j.has("matrix")) return read_calibration(j);
  j.expect_keys({"helmholtz", "offset"});
  const JsonReader pairs = j.at("helmholtz");
  const std::vector<JsonReader> e = pairs.elements();
  if (e.size() != kChannels) pairs.fail("expected 3 coil pairs (x, y, z)");
  std::array<HelmholtzPair, kChannels> p;
  for (int k = 0; k < kChannels; ++k) {
    e[k].expect_keys({"turns", "radius"});
    p[k] = {e[k].at("turns").number_in(1, 1e5), e[k].at("radius").number_in(0.001, 10.0, "m")};
  }
  const Vec3 offset = read_vec3(j.at("offset"));
  const Mat3 m = helmholtz_actuation(p);
  if (const auto problem = field_model_problem(m, offset)) pairs.fail(*problem);
  return FieldModel(m, offset);
}

ThermalParams read_thermal(const JsonReader& j) {
  j.expect_keys({"ambient", "time_constant", "thermal_resistance", "derate_temperature",
                 "trip_temperature"});
  ThermalParams t;
  t.ambient = j.at("ambient").number();
  t.time_constant = j.at("time_constant").number_in(1.0, 1e5, "s");
  t.thermal_resistance = j.at("thermal_resistance").number_in(1e-3, 1e3, "K/W");
  t.derate_temperature = j.at("derate_temperature").number();
  t.trip_temperature = j.at("trip_temperature").number();
  if (!(t.derate_temperature > t.ambient)) j.at("derate_temperature").fail("must be above the ambient temperature");
  if (!(t.trip_temperature > t.derate_temperature)) j.at("trip_temperature").fail("must be above derate_temperature");
  return t;
}

CoilSpec read_coil(const JsonReader& j, double supply_voltage) {
  j.expect_keys({"resistance", "inductance", "max_current", "thermal"}, {"max_rate"});
  CoilSpec c;
  c.channel.resistance = j.at("resistance").number_in(1e-3, 1e3, "ohm");
  c.channel.inductance = j.at("inductance").number_in(1e-6, 10.0, "H");
  c.channel.max_current = j.at("max_current").number_in(1e-3, kMaxCoilCurrent, "A");
  c.channel.thermal = read_thermal(j.at("thermal"));
  const double headroom = supply_voltage - c.channel.resistance * c.channel.max_current;
  if (!(headroom > 0.0)) {
    j.at("max_current").fail(fmt::format("the {:.6g} V supply cannot drive max_current {:.6g} A through {:.6g} ohm "
                                         "(needs more than {:.6g} V)",
                                         supply_voltage, c.channel.max_current, c.channel.resistance,
                                         c.channel.resistance * c.channel.max_current));
  }
  // The slowest the coil can follow at full current: di/dt = (V − R·I_max)/L.
  c.max_rate = headroom / c.channel.inductance;
  if (const auto explicit_rate = j.find("max_rate")) {
    c.max_rate = std::min(c.max_rate, explicit_rate->positive_number());
  }
  return c;
}

LinkSettings read_link(const JsonReader& j) {
  LinkSettings link;
  if (const auto v = j.find("reconnect_interval")) link.reconnect_interval = v->number_in(0.01, 60.0, "s");
  if (const auto v = j.find("link_timeout")) link.link_timeout = v->number_in(0.01, kMaxWatchdog, "s");
  if (const auto v = j.find("baud")) {
    link.baud = v->int32();
    if (!is_supported_baud(link.baud)) v->fail("unsupported baud rate " + std::to_string(link.baud));
  }
  if (const auto v = j.find("device")) {
    link.device = v->string();
    if (link.device.empty()) v->fail("empty device path");
  }
  return link;
}

BackendConfig read_backend(const JsonReader& j) {
  const std::string kind = j.at("kind").string();
  BackendConfig b;
  if (kind == "sim") {
    j.expect_keys({"kind"});
    b.kind = BackendKind::kSim;
  } else if (kind == "emulator") {
    j.expect_keys({"kind"}, {"reconnect_interval", "link_timeout"});
    b.kind = BackendKind::kEmulator;
  } else if (kind == "serial") {
    j.expect_keys({"kind", "device"}, {"baud", "reconnect_interval", "link_timeout"});
    b.kind = BackendKind::kSerial;
  } else {
    j.at("kind").fail("unknown backend \"" + kind + "\" (expected \"serial\", \"emulator\" or \"sim\")");
  }
  b.link = read_link(j);
  return b;
}

}  // namespace

CoilDriverConfig read_coil_driver_config(const std::filesystem::path& path) {
  const nlohmann::json doc = read_json_document(path, {formats::kCoils});
  const JsonReader root(doc, path.string());
  root.expect_keys({"field_model", "coils", "supply_voltage", "max_power", "max_field",
                    "pivot_elevation", "watchdog_timeout", "tick_period", "status_period",
                    "shutdown_timeout", "zero_current_tolerance", "backend"},
                   {"emulator"});
  const FieldModel model = read_field_model(root.at("field_model"), path);
  const double supply = root.at("supply_voltage").number_in(0.1, 1000.0, "V");

  const JsonReader coils = root.at("coils");
  const std::vector<JsonReader> coil_list = coils.elements();
  if (coil_list.size() != kChannels) coils.fail("expected 3 coils (x, y, z)");
  ControllerSettings c;
  EmulatorSettings emulator = default_emulator_settings();
  emulator.supply_voltage = supply;
  for (int k = 0; k < kChannels; ++k) {
    const CoilSpec spec = read_coil(coil_list[k], supply);
    c.limits.max_current(k) = spec.channel.max_current;
    c.limits.resistance(k) = spec.channel.resistance;
    c.max_rate(k) = spec.max_rate;
    c.thermal[k] = spec.channel.thermal;
    emulator.channels[k] = spec.channel;
  }
  c.limits.max_power = root.at("max_power").number_in(0.1, 1e4, "W");
  c.command.max_magnitude = root.at("max_field").number_in(1e-6, kMaxCommandedField, "T");
  c.command.pivot_elevation = root.at("pivot_elevation").positive_number();
  if (!(c.command.pivot_elevation < kPi / 2.0)) root.at("pivot_elevation").fail("must be below pi/2");

  CoilDriverConfig config{model, c, read_backend(root.at("backend")), emulator};
  config.tick_period = root.at("tick_period").number_in(0.001, 0.1, "s");
  config.controller.max_step = 2.0 * config.tick_period;
  config.controller.watchdog_timeout = root.at("watchdog_timeout").number_in(0.002, kMaxWatchdog, "s");
  if (!(config.controller.watchdog_timeout > config.tick_period)) {
    root.at("watchdog_timeout").fail("must be longer than tick_period");
  }
  config.status_period = root.at("status_period").number_in(0.01, 10.0, "s");
  config.shutdown_timeout = root.at("shutdown_timeout").number_in(0.1, 60.0, "s");
  config.zero_current_tolerance = root.at("zero_current_tolerance").number_in(1e-6, 0.5, "A");
  if (const auto e = root.find("emulator")) {
    e->expect_keys({}, {"watchdog_timeout", "telemetry_period"});
    if (const auto v = e->find("watchdog_timeout")) config.emulator.watchdog_timeout = v->number_in(0.002, 60.0, "s");
    if (const auto v = e->find("telemetry_period")) config.emulator.telemetry_period = v->number_in(0.001, 10.0, "s");
  }
  if (config.backend.kind == BackendKind::kEmulator &&
      !(config.emulator.telemetry_period < config.backend.link.link_timeout)) {
    root.at("backend").fail("link_timeout must be longer than the emulator's telemetry_period");
  }
  return config;
}

}  // namespace mmc::coil
