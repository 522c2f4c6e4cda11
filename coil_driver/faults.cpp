#include "coil_driver/faults.hpp"

#include <array>
#include <string_view>
#include <utility>

namespace mmc::coil::fault {

std::string describe(std::uint32_t faults) {
  constexpr std::array<std::pair<std::uint32_t, std::string_view>, 7> kNames = {{
      {kWatchdog, "watchdog"},
      {kOvertemp, "overtemp"},
      {kOvercurrent, "overcurrent"},
      {kLink, "link"},
      {kDerated, "derated"},
      {kSaturated, "saturated"},
      {kRejected, "rejected"},
  }};
  std::string text;
  for (const auto& [bit, name] : kNames) {
    if ((faults & bit) == 0) continue;
    if (!text.empty()) text += ", ";
    text += name;
  }
  return text.empty() ? "none" : text;
}

}  // namespace mmc::coil::fault
