#include "tools/lab/lcm_log/replayer.hpp"

#include <algorithm>
#include <cassert>
#include <chrono>
#include <optional>

namespace mmc::lcm_log {
namespace {

double steady_seconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

}  // namespace

ReplayStats replay_log(EventLogReader& log, lcm::LCM& lcm, const ReplayOptions& options, const ReplayWait& wait) {
  assert(options.speed > 0.0 && options.max_gap_s > 0.0);
  ReplayStats stats;
  std::optional<std::int64_t> previous_utime;
  // When the event is due on the wall clock: the first at once, each later one its gap to the one
  // before after that one's due time, so a slow publish never accumulates into drift.
  double due = steady_seconds();
  while (const std::optional<LogEvent> event = log.next()) {
    if (!options.channels.accepts(event->channel)) {
      ++stats.skipped;
      continue;
    }
    if (previous_utime) {
      // In floating point: stamps from outside may be as far apart as int64 allows.
      const double gap =
          1e-6 * (static_cast<double>(event->timestamp) - static_cast<double>(*previous_utime)) / options.speed;
      if (gap > options.max_gap_s) ++stats.capped_gaps;
      due += std::clamp(gap, 0.0, options.max_gap_s);
    }
    previous_utime = event->timestamp;
    if (!wait(std::max(0.0, due - steady_seconds()))) {
      stats.stopped = true;
      break;
    }
    lcm.publish(event->channel, event->data.data(), static_cast<unsigned int>(event->data.size()));
    ++stats.published;
  }
  return stats;
}

}  // namespace mmc::lcm_log
