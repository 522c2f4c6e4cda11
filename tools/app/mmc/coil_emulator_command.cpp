// mmc coil-emulator --pty: the coil amplifier firmware, emulated on a pseudo-terminal.

#include <chrono>
#include <iostream>

#include "coil_driver/coil_config.hpp"
#include "coil_driver/faults.hpp"
#include "coil_driver/pty_emulator.hpp"
#include "tools/app/cli/arg_parser.hpp"
#include "tools/app/mmc/commands.hpp"
#include "tools/lab/node/stop_signal.hpp"

namespace mmc::tools {
namespace {

double monotonic_seconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

}  // namespace

int run_coil_emulator(const Args& args) {
  cli::ArgParser p("mmc coil-emulator",
                   "Emulate the coil amplifier firmware on a pseudo-terminal: simulated R-L coils, "
                   "the device's own watchdog, current limit and temperature trip, speaking the "
                   "firmware protocol. Point a coil driver's serial backend at the printed device.");
  p.add_flag("--pty", "serve on a new pseudo-terminal (the only transport)");
  p.add_option("--link", "PATH", "also make PATH a symbolic link to the terminal (stable name)");
  p.add_option("--config", "COILS.json", "take the coils from a coil driver configuration");
  p.add_option("--watchdog", "S", "device watchdog timeout, seconds (overrides the configuration)", std::nullopt,
               cli::Range::positive());
  p.add_option("--telemetry-period", "S", "telemetry period, seconds (overrides the configuration)", std::nullopt,
               cli::Range::positive());
  p.set_epilog(
      "Without --config: three 2 ohm, 10 mH coils limited to 5 A on a 24 V supply, watchdog\n"
      "0.5 s, telemetry every 20 ms. Runs until SIGINT/SIGTERM; prints the device path first,\n"
      "then one line per change of the device's faults.");
  if (!p.parse(args, std::cout)) return cli::kExitOk;
  if (!p.flag("--pty")) throw cli::UsageError("mmc coil-emulator: --pty is required (the only transport)");
  coil::EmulatorSettings settings = p.has("--config")
                                        ? coil::read_coil_driver_config(p.get("--config")).emulator
                                        : coil::default_emulator_settings();
  if (p.has("--watchdog")) settings.watchdog_timeout = p.get_double("--watchdog");
  if (p.has("--telemetry-period")) settings.telemetry_period = p.get_double("--telemetry-period");
  if (!(settings.watchdog_timeout > 0.0) || !(settings.telemetry_period > 0.0)) {
    throw cli::UsageError("mmc coil-emulator: --watchdog and --telemetry-period must be positive");
  }

  node::StopSignal stop;
  coil::PtyEmulator emulator(settings, p.has("--link") ? p.get("--link") : "", monotonic_seconds());
  std::cout << "coil emulator on " << emulator.terminal_path();
  if (p.has("--link")) std::cout << " (link " << p.get("--link") << ")";
  std::cout << std::endl;
  std::uint32_t faults = 0;
  while (stop.poll() == 0) {
    emulator.wait(1);
    emulator.service(monotonic_seconds());
    if (emulator.device().faults() != faults) {
      faults = emulator.device().faults();
      std::cout << "device faults: " << coil::fault::describe(faults) << std::endl;
    }
  }
  std::cout << "coil emulator stopped" << std::endl;
  return cli::kExitOk;
}

}  // namespace mmc::tools
