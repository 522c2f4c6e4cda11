// mmc view --lab LAB.json [--http HOST:PORT]: the live view of a running lab in a browser.

#include <iostream>

#include "core/error.hpp"
#include "tools/app/cli/arg_parser.hpp"
#include "tools/app/mmc/commands.hpp"
#include "tools/lab/config/lab_config.hpp"
#include "tools/lab/lcm_bridge/subscription.hpp"
#include "tools/lab/live_view/live_server.hpp"
#include "tools/lab/node/node_bus.hpp"
#include "tools/lab/node/node_loop.hpp"

namespace mmc::tools {
namespace {

struct Endpoint {
  std::string host;
  int port = 0;
};

Endpoint endpoint_of(const std::string& text) {
  const std::size_t colon = text.rfind(':');
  const auto bad = [&] {
    return cli::UsageError("mmc view: --http \"" + text + "\" is not HOST:PORT (e.g. 127.0.0.1:8080; port 0: any free port)");
  };
  if (colon == std::string::npos || colon == 0 || colon + 1 == text.size()) throw bad();
  Endpoint e{text.substr(0, colon), 0};
  try {
    std::size_t used = 0;
    e.port = std::stoi(text.substr(colon + 1), &used);
    if (used != text.size() - colon - 1 || e.port < 0 || e.port > 65535) throw bad();
  } catch (const std::logic_error&) {
    throw bad();
  }
  return e;
}

live_view::LabFacts facts_of(const lab::LabConfig& lab) {
  live_view::LabFacts f{lab.workspace().width, lab.workspace().height, lab.cube_radius(), std::nullopt};
  if (lab.coils) {
    const auto& m = lab.coils->controller.limits.max_current;
    f.max_current = std::array<double, 3>{m.x(), m.y(), m.z()};
  }
  return f;
}

}  // namespace

int run_view(const Args& args) {
  cli::ArgParser p("mmc view", "Serve a live view of a running lab: the table as the vision tracks it (and the "
                               "simulator's truth on a simulated table), the field, the plan and the coils, "
                               "updated as messages arrive (server-sent events). Open the printed address in "
                               "a browser; stop with Ctrl-C.");
  p.add_required_option("--lab", "LAB.json", "the lab file mmcd runs (its LCM URL, workspace and coils)");
  p.add_option("--http", "HOST:PORT", "where to serve; loopback unless you name another address", "127.0.0.1:8080");
  if (!p.parse(args, std::cout)) return cli::kExitOk;
  const Endpoint at = endpoint_of(p.get("--http"));
  const lab::LabConfig lab = lab::read_lab_config(p.get("--lab"));

  node::NodeBus bus("mmc view", lab.lcm_url);
  node::NodeLoop loop(bus.lcm(), bus.stop(), "view");
  live_view::LiveSnapshot snapshot(facts_of(lab));
  lcm_bridge::Rejections rejections(std::cerr, "mmc view");
  const auto feed = [&](auto handler) { return [&snapshot, handler](const auto& m) { (snapshot.*handler)(m); }; };
  lcm_bridge::Subscription<workspace_state_t> states(bus.lcm(), "MMC_STATE", feed(&live_view::LiveSnapshot::on_state), &rejections);
  lcm_bridge::Subscription<sim_truth_t> truth(bus.lcm(), "MMC_SIM_TRUTH", feed(&live_view::LiveSnapshot::on_truth), &rejections);
  lcm_bridge::Subscription<plan_t> plans(bus.lcm(), "MMC_PLAN", feed(&live_view::LiveSnapshot::on_plan), &rejections);
  lcm_bridge::Subscription<field_cmd_t> field(bus.lcm(), "MMC_FIELD_CMD", feed(&live_view::LiveSnapshot::on_field), &rejections);
  lcm_bridge::Subscription<coil_status_t> coils(bus.lcm(), "MMC_COIL_STATUS", feed(&live_view::LiveSnapshot::on_coils), &rejections);
  lcm_bridge::Subscription<heartbeat_t> beats(bus.lcm(), "MMC_HEARTBEAT", feed(&live_view::LiveSnapshot::on_heartbeat), &rejections);
  live_view::LiveServer server(snapshot, at.host, at.port);
  std::cout << "mmc view: serving http://" << at.host << ":" << server.port() << "/" << std::endl;
  loop.run();
  return cli::kExitOk;
}

}  // namespace mmc::tools
