#pragma once
// The live view's page: one HTML document with its script, drawing the table (tracked cubes
// filled, the simulator's truth outlined), the field, the plan and the coils from the snapshot
// it was served with, then from the "/events" stream.

#include <string>
#include <string_view>

namespace mmc::live_view {

/// The page, showing `snapshot_json` (LiveSnapshot::json()) until the first event arrives.
std::string live_page(std::string_view snapshot_json);

}  // namespace mmc::live_view
