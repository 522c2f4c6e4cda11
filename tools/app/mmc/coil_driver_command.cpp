// mmc coil-driver --config coils.json: the coil driver LCM node.

#include <iostream>

#include "coil_driver/coil_config.hpp"
#include "tools/app/cli/arg_parser.hpp"
#include "tools/lab/coil_node/coil_node.hpp"
#include "tools/app/mmc/commands.hpp"

namespace mmc::tools {

int run_coil_driver(const Args& args) {
  cli::ArgParser p("mmc coil-driver",
                   "Drive the coils from field commands: subscribes MMC_FIELD_CMD and "
                   "MMC_COIL_RESET, publishes MMC_COIL_CMD set-points and MMC_COIL_STATUS, "
                   "through the backend of the configuration (serial, emulator or sim). "
                   "SIGINT/SIGTERM ramps the currents to zero before exit.");
  p.add_required_option("--config", "COILS.json", "coil driver configuration (see tools/examples/coils/)");
  p.add_option("--lcm-url", "URL", "LCM provider URL (default: LCM's own default)", "");
  p.add_option("--auth-key", "KEY", "apply only field commands and resets authenticated with this key file "
                                    "(docs/security.md); mmcd always passes one");
  p.set_epilog(
      "Safety: currents never exceed the per-coil or total power limits (a request that would\n"
      "is scaled down, keeping the field direction), change no faster than the supply allows,\n"
      "and ramp to zero when field commands stop for watchdog_timeout; latched faults need a\n"
      "coil_reset_t on MMC_COIL_RESET. Exit 1 when a stop could not confirm zero current.");
  if (!p.parse(args, std::cout)) return cli::kExitOk;
  const coil::CoilDriverConfig config = coil::read_coil_driver_config(p.get("--config"));
  std::optional<lcm_bridge::AuthKey> key;
  if (p.has("--auth-key")) key = lcm_bridge::AuthKey::read(p.get("--auth-key"));
  return coil_node::run_coil_node(config, p.get("--lcm-url"), std::cerr, std::move(key)) == 0 ? cli::kExitOk
                                                                                            : cli::kExitFailure;
}

}  // namespace mmc::tools
