#include "tools/lab/node/node_bus.hpp"

#include "core/error.hpp"

namespace mmc::node {

NodeBus::NodeBus(std::string_view who, const std::string& url) : lcm_(url) {
  if (!lcm_.good()) throw UserError(std::string(who) + ": cannot open LCM at \"" + url + "\"");
}

}  // namespace mmc::node
