#include "tools/lcm_log/replayer.hpp"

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
  assert(options.speed > 0.0);
  ReplayStats stats;
  std::optional<std::int64_t> first_utime;
  const double began = steady_seconds();
  while (const std::optional<LogEvent> event = log.next()) {
    if (!options.channels.accepts(event->channel)) {
      ++stats.skipped;
      continue;
    }
    if (!first_utime) first_utime = event->timestamp;
    // Due relative to the first event, so a slow publish never accumulates into drift.
    const double due = began + 1e-6 * static_cast<double>(event->timestamp - *first_utime) / options.speed;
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
