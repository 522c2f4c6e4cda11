#pragma once
// Replaying an event log onto an LCM bus (`mmc replay`): the accepted events in file order,
// spaced as they were received, `speed` times faster. A wait is never longer than `max_gap_s`:
// a stamp far after the one before (a clock set forward, a hostile log) once made a replay
// sleep for hours. A stamp before the one before is published at once.

#include <cstdint>
#include <functional>

#include <lcm/lcm-cpp.hpp>

#include "tools/lab/lcm_log/event_log.hpp"

namespace mmc::lcm_log {

struct ReplayOptions {
  double speed = 1.0;  // > 0
  ChannelFilter channels;
  double max_gap_s = 1.0;  // > 0, wall seconds: the longest wait between two events
};

struct ReplayStats {
  std::int64_t published = 0;
  std::int64_t skipped = 0;      // events on channels the filter did not accept
  std::int64_t capped_gaps = 0;  // waits cut to max_gap_s
  bool stopped = false;          // the wait function asked to stop
};

/// Waits `seconds` (≥ 0) before the next event; returns false to stop the replay.
using ReplayWait = std::function<bool(double seconds)>;

/// Publishes the rest of `log` on `lcm`.
ReplayStats replay_log(EventLogReader& log, lcm::LCM& lcm, const ReplayOptions& options, const ReplayWait& wait);

}  // namespace mmc::lcm_log
