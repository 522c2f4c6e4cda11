// mmc replay log.lcm: publish a recorded LCM log again, as it was received.

#include <poll.h>

#include <cmath>
#include <cstdio>
#include <iostream>

#include <lcm/lcm-cpp.hpp>

#include "core/error.hpp"
#include "tools/app/cli/arg_parser.hpp"
#include "tools/lab/lcm_log/replayer.hpp"
#include "tools/app/mmc/commands.hpp"
#include "tools/lab/node/node_bus.hpp"

namespace mmc::tools {

int run_replay(const Args& args) {
  cli::ArgParser p("mmc replay", "Publish the messages of an LCM event log again, in order and spaced as they "
                                 "were received (divided by --speed), waiting at most 1 s between two.");
  p.add_positional("log", "the log file (mmc record, lcm-logger)");
  p.add_option("--speed", "X", "replay X times faster than recorded", "1", cli::Range::positive());
  p.add_option("--channels", "REGEX", "replay only channels matching this regular expression (whole name)");
  p.add_option("--lcm-url", "URL", "LCM provider URL (default: LCM's own default)", "");
  if (!p.parse(args, std::cout)) return cli::kExitOk;
  lcm_log::ReplayOptions options;
  options.speed = p.get_double("--speed");
  if (p.has("--channels")) options.channels = lcm_log::ChannelFilter(p.get("--channels"), "--channels");
  lcm_log::EventLogReader log(p.positional("log"));

  node::NodeBus bus("mmc replay", p.get("--lcm-url"));
  lcm::LCM& lcm = bus.lcm();
  // Waits on the stop signal, so SIGINT/SIGTERM ends a replay at once.
  const auto wait = [&](double seconds) {
    pollfd fd{bus.stop().fd(), POLLIN, 0};
    poll(&fd, 1, static_cast<int>(std::ceil(seconds * 1000.0)));
    return bus.stop().poll() == 0;
  };
  const lcm_log::ReplayStats stats = lcm_log::replay_log(log, lcm, options, wait);
  std::fprintf(stderr, "mmc replay: %lld messages published, %lld on other channels skipped%s\n",
               static_cast<long long>(stats.published), static_cast<long long>(stats.skipped),
               stats.stopped ? " (stopped)" : "");
  if (stats.capped_gaps > 0) {
    std::fprintf(stderr, "mmc replay: %lld gaps between events longer than %g s (jumps of the log's clock) were cut to %g s\n",
                 static_cast<long long>(stats.capped_gaps), options.max_gap_s, options.max_gap_s);
  }
  if (log.skipped_bytes() > 0) {
    std::fprintf(stderr, "mmc replay: %llu bytes in %llu places were not events (damaged, or cut off) and were skipped\n",
                 static_cast<unsigned long long>(log.skipped_bytes()), static_cast<unsigned long long>(log.skipped_places()));
  }
  return cli::kExitOk;
}

}  // namespace mmc::tools
