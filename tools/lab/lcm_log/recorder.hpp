#pragma once
// Recording what an LCM bus carries into an event log (`mmc record`): every message on the
// accepted channels, with the time it was received, in the order it arrived. Each event goes
// to the file as it arrives (one write per message), so a recorder that is killed loses none.

#include <cstdint>
#include <filesystem>
#include <optional>
#include <set>
#include <string>

#include <lcm/lcm-cpp.hpp>

#include "tools/lab/lcm_bridge/subscription.hpp"
#include "tools/lab/lcm_log/event_log.hpp"

namespace mmc::lcm_log {

class LogRecorder {
 public:
  /// Creates `path` (or appends to it) and records from now on (messages arrive in
  /// lcm.handle()). Throws UserError when the file cannot be created.
  LogRecorder(lcm::LCM& lcm, const std::filesystem::path& path, ChannelFilter channels,
              EventLogWriter::Mode mode = EventLogWriter::Mode::kReplace);

  std::int64_t events() const { return writer_.events(); }
  std::size_t channels() const { return channels_.size(); }
  /// Why recording stopped (the file could not be written), if it did.
  const std::optional<std::string>& error() const { return error_; }

 private:
  EventLogWriter writer_;
  ChannelFilter filter_;
  std::set<std::string> channels_;
  std::optional<std::string> error_;
  lcm_bridge::RawSubscription subscription_;  // last: it may call back as soon as it exists
};

}  // namespace mmc::lcm_log
