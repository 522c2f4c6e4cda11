#pragma once
// Replaying an event log onto an LCM bus (`mmc replay`): the accepted events in file order,
// spaced as they were received, `speed` times faster.

#include <cstdint>
#include <functional>

#include <lcm/lcm-cpp.hpp>

#include "tools/lcm_log/event_log.hpp"

namespace mmc::lcm_log {

struct ReplayOptions {
  double speed = 1.0;  // > 0
  ChannelFilter channels;
};

struct ReplayStats {
  std::int64_t published = 0;
  std::int64_t skipped = 0;  // events on channels the filter did not accept
  bool stopped = false;      // the wait function asked to stop
};

/// Waits `seconds` (≥ 0) before the next event; returns false to stop the replay.
using ReplayWait = std::function<bool(double seconds)>;

/// Publishes the rest of `log` on `lcm`.
ReplayStats replay_log(EventLogReader& log, lcm::LCM& lcm, const ReplayOptions& options, const ReplayWait& wait);

}  // namespace mmc::lcm_log
