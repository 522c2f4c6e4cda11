#pragma once
// LCM event logs as flat tables (`mmc log-export`): one file per channel, CSV or JSON Lines, for
// pandas, MATLAB or a spreadsheet. Messages are recognised by their type's fingerprint, whatever
// the channel. Column names carry their unit ("azimuth_rad", "current_x_A", "x_m",
// "temperature_x_degC"); every row starts with "log_utime_us" (when the logger received it) and
// "utime_us". A message with a list (the cubes of a state, the detections of a frame, the motions
// of a plan) gives one row per element, with the message's own columns repeated, or one row with
// the element columns empty when the list is empty: nothing is dropped. Camera frames export
// their description, not their pixels; message authentication codes export as "signed".

#include <cstdint>
#include <filesystem>
#include <map>
#include <string>

#include "tools/lab/lcm_log/event_log.hpp"

namespace mmc::lcm_log {

enum class ExportFormat { kCsv, kJsonLines };

struct ExportOptions {
  ExportFormat format = ExportFormat::kCsv;
  ChannelFilter channels;       // which channels to export (all by default)
  std::filesystem::path out_dir;  // made if missing; a file already there is replaced
};

struct ExportSummary {
  std::map<std::string, std::int64_t> rows;  // by file written (channel name + extension)
  std::int64_t messages = 0;                 // exported
  // By channel: messages whose fingerprint is of no mmc type (another program's, or damaged).
  std::map<std::string, std::int64_t> unknown;
  std::int64_t undecodable = 0;  // an mmc fingerprint whose message did not decode
};

/// Exports the log at `log`. Throws UserError naming the file when the log cannot be read or a
/// table cannot be written.
ExportSummary export_log(const std::filesystem::path& log, const ExportOptions& options);

}  // namespace mmc::lcm_log
