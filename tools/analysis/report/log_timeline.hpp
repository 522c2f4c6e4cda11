#pragma once
// The timeline of a recorded run (`mmc log-plot`), over the log's receive time:
//   field azimuth: commanded (MMC_FIELD_CMD), made by the coil currents (MMC_COIL_CMD's model
//                  field) and estimated by the vision (MMC_STATE)
//   field elevation: the commanded elevation code, and the tilt out of the table plane of the
//                    field the coil currents make (MMC_COIL_CMD's model field)
//   coil currents: measured and set-point per channel, with the limits of the coil file
//   coil temperatures: measured or estimated, with the derate and trip temperatures
//   cube x and y: tracked (MMC_STATE) against the truth of a simulated table (MMC_SIM_TRUTH)
//   markers: goals, plans and replans (a plan for a goal planned before; green: a plan, red: a
//            failed one), requests to separate by hand, and every change of the latching and
//            derating coil faults
// Long series are thinned to ~3000 points each; angle lines break where they wrap.

#include <filesystem>
#include <optional>

#include "coil_driver/coil_config.hpp"
#include "tools/analysis/report/svg_timeline.hpp"

namespace mmc::tools {

struct LogTimelineOptions {
  std::optional<coil::CoilDriverConfig> coils;  // the limits to draw, when known
  int max_cubes = 8;  // cubes whose positions are drawn (the first ones by id)
};

/// Reads the log at `log`; throws UserError naming it when it is no log.
Timeline log_timeline(const std::filesystem::path& log, const LogTimelineOptions& options = {});

}  // namespace mmc::tools
